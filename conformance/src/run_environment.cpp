// run_environment.cpp — the run's time and machine (run_environment.hpp).
#include "run_environment.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <array>
#include <ctime>

#include <fmt/format.h>

namespace rlw::conformance {

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  if (now == static_cast<std::time_t>(-1) || gmtime_r(&now, &utc) == nullptr) return "unknown";
  std::array<char, 32> text{};
  const std::size_t n = std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return n == 0 ? std::string("unknown") : std::string(text.data(), n);
}

std::string machineName() {
  std::array<char, 256> host{};
  const bool named = gethostname(host.data(), host.size() - 1) == 0 && host[0] != '\0';
  utsname system{};
  const std::string name = named ? std::string(host.data()) : std::string("unknown");
  if (uname(&system) != 0) return name;
  return fmt::format("{} ({} {} {})", name, system.sysname, system.release, system.machine);
}

}  // namespace rlw::conformance
