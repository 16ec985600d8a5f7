// The hand-written generators, registered in a fixed order: an op byte
// names the same generator as long as ops are only appended.
#pragma once

#include <span>

#include "fuzz.h"

namespace fuzz {

std::span<const Op> state_ops();  // fuzz_generators.cpp
std::span<const Op> array_ops();  // fuzz_arrays.cpp

// Helpers the generators share (fuzz_generators.cpp).
GLint get_int(GLenum pname);
// What a command illegal between glBegin and glEnd expects, given the errors
// its arguments would cause outside.
ErrorSet outside_only(Harness& h, ErrorSet outside);
// A primitive mode, now and then a bogus one.
GLenum pick_mode(Input& in);
// Entry points those ops call themselves; the rest are called generically.
bool has_hand_generator(const char* entry_point);

}  // namespace fuzz
