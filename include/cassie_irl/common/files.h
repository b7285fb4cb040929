// Writing files so that a failed write never replaces a good file and never passes in silence:
// every output goes to a temporary file beside its target, is checked (each write, the flush,
// fsync and the close), and only then renamed over the target. A failure throws IoError naming
// the path and the cause (ENOSPC, EFBIG, EACCES, ...), and the previous file stays as it was.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

#include "cassie_irl/common/errors.h"

namespace cassie_irl {

// a file that cannot be written (or read back) as asked: the message names the path, the cause
// and what to do about it
class IoError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

// writes bytes to path atomically (temporary + fsync + rename); creates no directories
void writeFileAtomic(const std::string& path, const std::string& bytes);

// CRC-32 (zlib's) of a file's contents, and its size
std::uint32_t crc32OfFile(const std::string& path, std::uint64_t* size = nullptr);

// For outputs written as a stream (traces, CSV tables): write to stream(), then commit(). Without a
// commit (an exception on the way) the temporary is removed and the target is left untouched.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path, std::ios::openmode mode = std::ios::out);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  std::ofstream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // checks the stream, flushes, fsyncs and renames the temporary over the target; throws IoError
  void commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// throws IoError naming path when the stream has failed (after a write to a file kept open, such
// as a metrics log appended row by row)
void checkStream(const std::ostream& stream, const std::string& path);

// SIGXFSZ (a file-size limit, `ulimit -f`) kills a process by default with no message; ignored,
// the write fails with EFBIG instead and is reported by the checks above. Call once from main().
void reportFileSizeLimitAsError();

}  // namespace cassie_irl
