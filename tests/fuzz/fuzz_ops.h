// The hand-written generators, registered in a fixed order: an op byte
// names the same generator as long as ops are only appended.
#pragma once

#include <vector>

#include "fuzz.h"

namespace fuzz {

void add_state_ops(std::vector<Op>& ops);  // fuzz_generators.cpp
void add_array_ops(std::vector<Op>& ops);  // fuzz_arrays.cpp
// Entry points those ops call themselves; the rest are called generically.
bool has_hand_generator(const char* entry_point);

}  // namespace fuzz
