#pragma once
// A bag file's structure, checked before rosbag_storage reads it.
//
// rosbag_storage (Debian's 1.15) trusts the lengths and offsets a bag holds: ros::Header::parse
// reads a header field's stated length past the header's end, a message's stated length and its
// index offset are used without a look at the chunk's size, and an index entry naming an unknown
// connection is dereferenced as a null pointer. A damaged bag therefore reads out of bounds or
// crashes instead of being refused. bagStructureProblem walks every record rosbag_storage reads
// when it opens a bag (format 2.0) and reads its messages through a View, with the same rules but
// with every length checked against the bytes that hold it, and names the first thing that would
// read out of bounds, ask for an absurd allocation, or is not what the format says.
//
// A bag without an index (its recording was cut off) passes: rosbag_storage refuses it itself,
// safely, with BagUnindexedException. The check reads the file once more and decompresses each
// compressed chunk once more (tens of milliseconds per 100 MB).
#include <cstdint>
#include <string>

namespace cassie_irl::graph {

// the largest chunk the check decompresses (rosbag record's chunks are 768 KB; a message larger
// than that makes a chunk of its size)
constexpr std::uint64_t kMaxBagChunkBytes = 256ull << 20;

// "" when rosbag_storage can open the bag at `path` and read all its indexed messages without
// reading past a buffer; else the first problem, phrased to follow "the bag ... : "
std::string bagStructureProblem(const std::string& path);

}  // namespace cassie_irl::graph
