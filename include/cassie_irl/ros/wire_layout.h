// The serialized layout of the project's messages, checked before roscpp deserializes bytes from
// a file or a peer: roscpp sizes each array from its length prefix before it looks whether the
// bytes are there, so one garbled prefix in a bag asks for gigabytes (fuzz finding of
// demonstration_bag, test/data/fuzz_findings/). The walk reads only the length prefixes and
// refuses a prefix that runs past the bytes, or bytes left over after the last field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace cassie_irl::graph {

// why `size` bytes are not one serialized cassie_irl/CassieState (the field and the lengths), or
// an empty string when they are
std::string cassieStateWireProblem(const std::uint8_t* data, std::size_t size);
// the same for cassie_irl/PDTarget
std::string pdTargetWireProblem(const std::uint8_t* data, std::size_t size);

}  // namespace cassie_irl::graph
