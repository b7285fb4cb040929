#include "cassie_irl/common/files.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

namespace cassie_irl {

namespace {

std::string cause(int err) {
  std::string s = std::strerror(err);
  if (err == ENOSPC)
    s += " (the disk is full: free space or choose another folder)";
  else if (err == EFBIG)
    s += " (a file-size limit, ulimit -f, stops it: raise the limit)";
  else if (err == EACCES || err == EROFS || err == EPERM)
    s += " (the folder is not writable: choose another)";
  else if (err == ENOENT)
    s += " (the folder does not exist: create it first)";
  return s;
}

// a temporary name beside path, unique to this process
std::string temporaryFor(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

// rename(tmp, path), removing tmp when it fails; errno-checked
void renameIntoPlace(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw IoError("cannot move '" + tmp + "' into place at '" + path + "': " + cause(err) +
                  "; the previous file is kept");
  }
}

// fsync(tmp) then renameIntoPlace; errno-checked
void syncAndRename(const std::string& tmp, const std::string& path) {
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    std::remove(tmp.c_str());
    throw IoError("cannot write '" + path + "': " + cause(err) + "; the previous file is kept");
  }
  ::close(fd);
  renameIntoPlace(tmp, path);
}

}  // namespace

void writeFileAtomic(const std::string& path, const std::string& bytes) {
  const std::string tmp = temporaryFor(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError("cannot write '" + path + "': " + cause(errno) + "; the previous file is kept");
  std::size_t done = 0;
  int err = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    std::remove(tmp.c_str());
    throw IoError("cannot write '" + path + "': " + cause(err) + "; the previous file is kept");
  }
  renameIntoPlace(tmp, path);
}

std::uint32_t crc32OfFile(const std::string& path, std::uint64_t* size) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw IoError("cannot read '" + path + "': " + cause(errno));
  uLong c = crc32(0L, Z_NULL, 0);
  std::uint64_t total = 0;
  std::string buf(1 << 20, '\0');
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const std::streamsize n = f.gcount();
    if (n <= 0) break;
    c = crc32(c, reinterpret_cast<const Bytef*>(buf.data()), static_cast<uInt>(n));
    total += static_cast<std::uint64_t>(n);
  }
  if (f.bad()) throw IoError("cannot read '" + path + "': a read error");
  if (size) *size = total;
  return static_cast<std::uint32_t>(c);
}

AtomicFileWriter::AtomicFileWriter(std::string path, std::ios::openmode mode)
    : path_(std::move(path)), tmp_(temporaryFor(path_)) {
  out_.open(tmp_, mode | std::ios::out | std::ios::trunc);
  if (!out_) throw IoError("cannot write '" + path_ + "': " + cause(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFileWriter::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  const int err = errno;
  out_.close();
  if (!ok || !out_) {
    std::remove(tmp_.c_str());
    committed_ = true;
    throw IoError("cannot write '" + path_ + "': " + cause(err ? err : EIO) + "; the previous file is kept");
  }
  committed_ = true;
  syncAndRename(tmp_, path_);
}

void checkStream(const std::ostream& stream, const std::string& path) {
  if (!stream) {
    const int err = errno ? errno : EIO;
    throw IoError("cannot write '" + path + "': " + cause(err));
  }
}

void reportFileSizeLimitAsError() { std::signal(SIGXFSZ, SIG_IGN); }

}  // namespace cassie_irl
