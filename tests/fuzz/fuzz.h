#pragma once
// One harness per reader: each defines LLVMFuzzerTestOneInput, the libFuzzer entry point. The
// same sources build two ways: with clang and -fsanitize=fuzzer,address,undefined for `make
// fuzz`, and with replay_main.cc into plain executables whose ctest replays every corpus file
// (tests/fuzz/corpus/<harness>/), so each input that ever crashed stays a regression test.
// A harness accepts any bytes: bad input must end in InputError, never a crash, a sanitizer
// report, a leak or a hang; anything else escaping (std::exception included) is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace sensepath::fuzz {
inline std::string Bytes(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}
}  // namespace sensepath::fuzz
