// asan_default_options.cpp — the AddressSanitizer options of rlw_tool_tests itself (not of the rlw
// processes it starts). The tests that bound a command's memory run it as a child and read its peak
// from wait4; Linux keeps a process's high-water mark across exec, so the child's ru_maxrss is at
// least the test process's own peak when it forked. With ASan's default 256 MB quarantine of freed
// memory that peak alone came to 300 MB once the in-process tests before them had run, and the
// children's bound (300 MB) measured the test process instead. A 32 MB quarantine keeps the test
// process small; ASAN_OPTIONS, when set, still adds to or overrides this.
extern "C" const char* __asan_default_options();
extern "C" const char* __asan_default_options() { return "quarantine_size_mb=32"; }
