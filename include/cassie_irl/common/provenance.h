// What a trained artefact records about how it was made.
#pragma once

#include <string>

namespace cassie_irl {

// the short commit of the package's git checkout, with "+dirty" when tracked files differ;
// "unknown" outside a checkout
std::string gitCommit();
// the command line as one string
std::string commandLine(int argc, char** argv);

}  // namespace cassie_irl

namespace cassie_irl {
// "N cores, M GiB, <cpu model>" of this machine (from /proc)
std::string machineDescription();
// the BLAS kernels this process's matrix products run, e.g. "OpenBLAS, Haswell kernels
// (OPENBLAS_CORETYPE=Haswell)": OpenBLAS's own choice for the CPU, or the one OPENBLAS_CORETYPE
// forces. The learner's speed depends on it (on an AVX-512 CPU the AVX2 kernels run at half the
// rate: README, training speed). "no OpenBLAS in this process" where none is loaded
std::string blasDescription();
// now, in UTC, as 2026-12-15T18:30:00Z
std::string utcTimestamp();
}  // namespace cassie_irl
