// What every harness shares: the input as a file for the loaders that take a path, the rule for
// exceptions, and field values that break conversions (NaN, Inf, huge, wrong sizes).
//
// The rule: the project's documented errors (common/errors.h: ConfigError and its IoError,
// ModelError, InvalidArgument, SimulationError) are the expected answer to a bad input. Any other
// exception is a finding: it is printed and the harness aborts, so libFuzzer keeps the input.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <typeinfo>
#include <vector>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::fuzz {

// a file of this process under /dev/shm (memory, no disk wear), removed at exit
class InputFile {
 public:
  explicit InputFile(const std::string& name)
      : path_(baseDir() + "/cassie_irl_fuzz_" + std::to_string(::getpid()) + "_" + name) {}
  ~InputFile() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::fprintf(stderr, "fuzz harness: cannot write %s\n", path_.c_str());
      std::abort();
    }
    return path_;
  }
  const std::string& path() const { return path_; }

  static std::string baseDir() {
    std::error_code ec;
    return std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm" : "/tmp";
  }

 private:
  std::string path_;
};

// runs f; a documented error is a valid answer, anything else aborts with its text
template <class F>
void expectDocumentedErrors(const char* harness, F&& f) {
  try {
    f();
  } catch (const ConfigError&) {
  } catch (const ModelError&) {
  } catch (const InvalidArgument&) {
  } catch (const SimulationError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FINDING (%s): undocumented exception %s: %s\n", harness, typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "FINDING (%s): undocumented non-std exception\n", harness);
    std::abort();
  }
}

// a finding that is not a crash: a broken promise of the reader (e.g. a non-finite value accepted)
[[noreturn]] inline void finding(const char* harness, const std::string& what) {
  std::fprintf(stderr, "FINDING (%s): %s\n", harness, what.c_str());
  std::abort();
}

// how often a field is awkward: 3 in awkwardOdds() (4: most fields; a harness raises it, e.g. to
// 1024 for a "sane" input whose few bad fields must get past the others' checks)
inline int& awkwardOdds() {
  static int odds = 4;
  return odds;
}

// a double that a message field may carry: often one of the awkward ones
inline double awkwardDouble(FuzzedDataProvider& in) {
  static const double kSpecial[] = {std::numeric_limits<double>::quiet_NaN(),
                                    std::numeric_limits<double>::infinity(),
                                    -std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::max(),
                                    std::numeric_limits<double>::lowest(),
                                    std::numeric_limits<double>::denorm_min(),
                                    1e300,
                                    -1e300,
                                    3.5e38,
                                    -3.5e38,
                                    1e9,
                                    -1e9,
                                    0.0,
                                    -0.0,
                                    1.0,
                                    -1.0};
  switch (in.ConsumeIntegralInRange<int>(0, awkwardOdds() - 1)) {
    case 0:
      return in.PickValueInArray(kSpecial);
    case 1:
      return in.ConsumeFloatingPoint<double>();
    case 2: {
      // raw bits: every NaN payload and subnormal
      const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
      double d;
      static_assert(sizeof d == sizeof bits);
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    default:
      return in.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
  }
}

// the size an array field gets: usually the expected one, else anything up to twice it
inline std::size_t awkwardSize(FuzzedDataProvider& in, std::size_t expected) {
  if (in.ConsumeIntegralInRange<int>(0, awkwardOdds() / 2) != 0) return expected;
  return in.ConsumeIntegralInRange<std::size_t>(0, 2 * expected + 1);
}

inline void fillDoubles(FuzzedDataProvider& in, std::vector<double>& v, std::size_t expected) {
  v.resize(awkwardSize(in, expected));
  for (double& x : v) x = awkwardDouble(in);
}

}  // namespace cassie_irl::fuzz
