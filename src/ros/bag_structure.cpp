#include "cassie_irl/ros/bag_structure.h"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace cassie_irl::graph {
namespace {

// the record kinds of the bag format 2.0 (the 'op' field of a record's header)
constexpr std::uint8_t kOpMessageDefinition = 0x01, kOpMessageData = 0x02, kOpFileHeader = 0x03, kOpIndexData = 0x04,
                       kOpChunk = 0x05, kOpChunkInfo = 0x06, kOpConnection = 0x07;
// ros::Header::parse refuses a longer field
constexpr std::uint32_t kMaxFieldBytes = 1000000;
const std::string kVersionLine = "#ROSBAG V2.0\n";

struct Problem : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void problem(const std::string& what) { throw Problem(what); }

std::string at(std::uint64_t pos) { return " at byte " + std::to_string(pos); }

using Fields = std::map<std::string, std::string>;

// a record header's fields (each a 4-byte length, then name=value), as ros::Header::parse reads
// them, but a field that runs past the header's end is refused instead of read
Fields parseHeader(const char* p, std::uint64_t n, const std::string& what) {
  Fields fields;
  std::uint64_t i = 0;
  while (i < n) {
    if (n - i < 4) problem(what + ": a field's length is cut off by the header's end");
    std::uint32_t len = 0;
    std::memcpy(&len, p + i, 4);
    i += 4;
    if (len > kMaxFieldBytes || len > n - i) {
      problem(what + ": a field of " + std::to_string(len) + " bytes runs past the header's end (" +
              std::to_string(n - i) + " bytes left)");
    }
    const std::string_view field(p + i, len);
    i += len;
    const std::size_t eq = field.find('=');
    if (eq == std::string_view::npos) problem(what + ": a header field without '='");
    fields[std::string(field.substr(0, eq))] = std::string(field.substr(eq + 1));
  }
  return fields;
}

const std::string& field(const Fields& f, const char* name, const std::string& what) {
  const auto it = f.find(name);
  if (it == f.end()) problem(what + " has no '" + name + "' field");
  return it->second;
}

template <class T>
T fixedField(const Fields& f, const char* name, const std::string& what) {
  const std::string& v = field(f, name, what);
  if (v.size() != sizeof(T)) {
    problem(what + "'s '" + name + "' field holds " + std::to_string(v.size()) + " bytes, not " +
            std::to_string(sizeof(T)));
  }
  T x;
  std::memcpy(&x, v.data(), sizeof(T));
  return x;
}

void requireOp(const Fields& f, std::uint8_t op, const std::string& what) {
  const auto got = fixedField<std::uint8_t>(f, "op", what);
  if (got != op) problem(what + " is of kind " + std::to_string(got) + ", not " + std::to_string(op));
}

std::uint32_t u32(const char* p) {
  std::uint32_t x = 0;
  std::memcpy(&x, p, 4);
  return x;
}

// the file, read only where its size allows
class BagFile {
 public:
  explicit BagFile(const std::string& path) : in_(path, std::ios::binary) {
    if (!in_) problem("it cannot be opened for reading");
    in_.seekg(0, std::ios::end);
    const std::streamoff size = in_.tellg();
    if (!in_ || size < 0) problem("its size cannot be read (not a regular file?)");
    size_ = static_cast<std::uint64_t>(size);
  }
  std::uint64_t size() const { return size_; }

  std::string bytes(std::uint64_t pos, std::uint64_t n, const std::string& what) {
    if (pos > size_ || n > size_ - pos) {
      problem(what + at(pos) + " needs " + std::to_string(n) + " bytes, past the file's end (" + std::to_string(size_) +
              " bytes)");
    }
    std::string s(n, '\0');
    in_.seekg(static_cast<std::streamoff>(pos));
    in_.read(s.data(), static_cast<std::streamsize>(n));
    if (!in_) problem(what + at(pos) + " cannot be read (an I/O error)");
    return s;
  }
  std::uint32_t u32At(std::uint64_t pos, const std::string& what) { return u32(bytes(pos, 4, what).data()); }

  // a 4-byte length and the header it measures, at pos; pos moves past them
  Fields header(std::uint64_t& pos, const std::string& what) {
    const std::uint32_t len = u32At(pos, what + "'s header length");
    const std::string h = bytes(pos + 4, len, what + "'s header");
    pos += 4 + std::uint64_t{len};
    return parseHeader(h.data(), h.size(), what);
  }

  // a record's header, its 4-byte data length and its kind, read in rosbag's order; pos moves to
  // the record's data
  Fields record(std::uint64_t& pos, std::uint8_t op, const std::string& what, std::uint32_t* data_len = nullptr) {
    const Fields fields = header(pos, what);
    const std::uint32_t len = u32At(pos, what + "'s data length");
    pos += 4;
    requireOp(fields, op, what);
    if (data_len) *data_len = len;
    return fields;
  }

 private:
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

// a chunk's records as rosbag_storage holds them in memory: the raw bytes, or the decompressed
std::string chunkBytes(BagFile& f, const Fields& header, std::uint64_t data_pos, std::uint32_t stored,
                       const std::string& what) {
  const std::string& compression = field(header, "compression", what);
  const auto size = fixedField<std::uint32_t>(header, "size", what);
  if (compression == "none") return f.bytes(data_pos, stored, what + "'s data");
  if (compression != "bz2" && compression != "lz4") {
    problem(what + " uses the compression '" + compression + "' (rosbag knows none, bz2 and lz4)");
  }
  if (size > kMaxBagChunkBytes) {
    problem(what + " says it holds " + std::to_string(size) + " bytes, more than the " +
            std::to_string(kMaxBagChunkBytes >> 20) + " MiB any recorder writes");
  }
  std::string packed = f.bytes(data_pos, stored, what + "'s data");
  std::string out(size, '\0');
  unsigned int got = size;
  int rc = 0;
  if (compression == "bz2") {
    rc = BZ2_bzBuffToBuffDecompress(out.data(), &got, packed.data(), static_cast<unsigned int>(packed.size()), 0, 0);
    if (rc != BZ_OK) problem(what + "'s bz2 data does not decompress (bzip2 error " + std::to_string(rc) + ")");
  } else {
    rc = roslz4_buffToBuffDecompress(packed.data(), static_cast<unsigned int>(packed.size()), out.data(), &got);
    if (rc != ROSLZ4_OK) problem(what + "'s lz4 data does not decompress (roslz4 error " + std::to_string(rc) + ")");
  }
  if (got != size) {
    problem(what + " decompresses to " + std::to_string(got) + " bytes, not the " + std::to_string(size) +
            " its header says");
  }
  return out;
}

// the record an index entry points to, walked as rosbag_storage's readMessageDataHeaderFromBuffer
// walks it: headers (skipping message-definition and connection records by their header only),
// then the message's bytes, all inside the chunk
void checkMessage(const std::string& chunk, std::uint32_t offset, const std::set<std::uint32_t>& connections,
                  const std::string& chunk_name) {
  const std::uint64_t n = chunk.size();
  const std::string what = "the message at offset " + std::to_string(offset) + " of " + chunk_name;
  std::uint64_t o = offset;
  std::uint8_t op = 0;
  Fields h;
  std::uint32_t data_len = 0;
  do {
    if (o > n || n - o < 4) problem(what + " starts past the chunk's end (" + std::to_string(n) + " bytes)");
    const std::uint32_t header_len = u32(chunk.data() + o);
    if (n - o - 4 < std::uint64_t{header_len} + 4) {
      problem(what + ": its header of " + std::to_string(header_len) + " bytes runs past the chunk's end");
    }
    h = parseHeader(chunk.data() + o + 4, header_len, what);
    data_len = u32(chunk.data() + o + 4 + header_len);
    op = fixedField<std::uint8_t>(h, "op", what);
    o += 8 + std::uint64_t{header_len};
  } while (op == kOpMessageDefinition || op == kOpConnection);
  if (op != kOpMessageData) problem(what + " is a record of kind " + std::to_string(op) + ", not a message");
  if (data_len > n - o) {
    problem(what + ": its " + std::to_string(data_len) + " bytes run past the chunk's end (" + std::to_string(n - o) +
            " bytes left)");
  }
  const auto connection = fixedField<std::uint32_t>(h, "conn", what);
  if (!connections.count(connection)) {
    problem(what + " is on connection " + std::to_string(connection) + ", which the bag does not list");
  }
}

// ros::TIME_MIN <= t <= ros::TIME_MAX: rosbag_storage keeps only such index entries
bool validTime(std::uint32_t sec, std::uint32_t nsec) { return (sec > 0 || nsec >= 1) && nsec <= 999999999u; }

void checkBag(BagFile& f) {
  if (f.size() < kVersionLine.size() || f.bytes(0, kVersionLine.size(), "the version line") != kVersionLine) {
    problem(
        "it does not start with '#ROSBAG V2.0' (not a bag, or a bag of the format 1.2 of before 2010: "
        "rewrite that with a current rosbag, e.g. `rosbag filter OLD.bag NEW.bag True`)");
  }
  std::uint64_t pos = kVersionLine.size();
  const Fields file_header = f.record(pos, kOpFileHeader, "the file header record");
  const auto index_pos = fixedField<std::uint64_t>(file_header, "index_pos", "the file header record");
  if (index_pos == 0) return;  // no index: rosbag_storage refuses the bag before reading further
  const auto connection_count = fixedField<std::uint32_t>(file_header, "conn_count", "the file header record");
  const auto chunk_count = fixedField<std::uint32_t>(file_header, "chunk_count", "the file header record");
  if (index_pos >= f.size()) {
    problem("its index" + at(index_pos) + " lies past the file's end (" + std::to_string(f.size()) +
            " bytes): the file was cut short");
  }

  // the index: connection records, then chunk-info records
  pos = index_pos;
  std::set<std::uint32_t> connections;
  for (std::uint32_t i = 0; i < connection_count; ++i) {
    const std::string what = "connection record " + std::to_string(i) + at(pos);
    const Fields c = f.header(pos, what);
    requireOp(c, kOpConnection, what);
    connections.insert(fixedField<std::uint32_t>(c, "conn", what));
    if (field(c, "topic", what).empty()) problem(what + " has an empty topic");
    f.header(pos, what + "'s connection header");
  }
  struct ChunkInfo {
    std::uint64_t pos;
    std::size_t connections;  // distinct connection ids: as many index records follow the chunk
  };
  std::vector<ChunkInfo> chunks;
  for (std::uint32_t i = 0; i < chunk_count; ++i) {
    const std::string what = "chunk-info record " + std::to_string(i) + at(pos);
    const Fields c = f.record(pos, kOpChunkInfo, what);
    if (fixedField<std::uint32_t>(c, "ver", what) != 1) problem(what + " is not of version 1");
    const auto chunk_pos = fixedField<std::uint64_t>(c, "chunk_pos", what);
    fixedField<std::uint64_t>(c, "start_time", what);
    fixedField<std::uint64_t>(c, "end_time", what);
    const auto count = fixedField<std::uint32_t>(c, "count", what);
    const std::string entries = f.bytes(pos, 8ull * count, what + "'s connection counts");
    pos += entries.size();
    std::set<std::uint32_t> ids;
    for (std::uint32_t k = 0; k < count; ++k) ids.insert(u32(entries.data() + 8 * k));
    if (chunk_pos < kVersionLine.size())
      problem(what + " points to byte " + std::to_string(chunk_pos) + ", inside the version line");
    chunks.push_back({chunk_pos, ids.size()});
  }

  // each chunk, the index records after it, and every message they point to
  for (const ChunkInfo& info : chunks) {
    const std::string what = "the chunk" + at(info.pos);
    std::uint64_t p = info.pos;
    std::uint32_t stored = 0;
    const Fields c = f.record(p, kOpChunk, what, &stored);
    const std::uint64_t data_pos = p;
    p += stored;
    std::vector<std::uint32_t> offsets;
    for (std::size_t k = 0; k < info.connections; ++k) {
      const std::string index_what = "index record " + std::to_string(k) + " of " + what;
      const Fields x = f.record(p, kOpIndexData, index_what);
      if (fixedField<std::uint32_t>(x, "ver", index_what) != 1) problem(index_what + " is not of version 1");
      const auto connection = fixedField<std::uint32_t>(x, "conn", index_what);
      if (!connections.count(connection)) {
        problem(index_what + " is for connection " + std::to_string(connection) + ", which the bag does not list");
      }
      const auto count = fixedField<std::uint32_t>(x, "count", index_what);
      const std::string entries = f.bytes(p, 12ull * count, index_what + "'s entries");
      p += entries.size();
      for (std::uint32_t e = 0; e < count; ++e) {
        const char* entry = entries.data() + 12 * e;
        if (validTime(u32(entry), u32(entry + 4))) offsets.push_back(u32(entry + 8));
      }
    }
    if (offsets.empty()) continue;
    const std::string chunk = chunkBytes(f, c, data_pos, stored, what);
    for (std::uint32_t offset : offsets) checkMessage(chunk, offset, connections, what);
  }
}

}  // namespace

std::string bagStructureProblem(const std::string& path) {
  try {
    BagFile f(path);
    checkBag(f);
    return "";
  } catch (const Problem& e) {
    return e.what();
  } catch (const std::bad_alloc&) {
    return "it asks for more memory than there is";
  }
}

}  // namespace cassie_irl::graph
