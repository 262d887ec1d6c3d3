# custom_adapter — a third-party robot adapter certified from outside RLW's tree
# (docs/vendor-guide.md): the adapter's library, then its conformance runner.
add_library(acme_adapter STATIC acme_adapter.cpp)
target_link_libraries(acme_adapter PUBLIC rlw::conformance rlw::emulator)
rlw_add_conformance(NAME acme TARGET acme_adapter FACTORY makeAcmeRobot ROBOT rx90)
