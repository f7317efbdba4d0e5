// PoCL's program binaries without their LLVM bitcode, so that a cached program loads in
// milliseconds instead of a tenth of a second.
//
// A PoCL binary ("poclbin", format 9 in PoCL 3.x) holds the program's LLVM bitcode
// (program.bc) and, per kernel, the machine code of its work-group function. Loading one, PoCL
// unpacks both into its own cache folder and, when program.bc is there, parses it (70-100 ms of
// LLVM for Luz's kernels on the 2-core build machine, most of a warm 64x64 render). Luz never
// needs it: the device layer turns PoCL's work-group specialisation off (driver_settings.cpp), so
// every launch runs the binary's generic work-group function, and PoCL takes a binary without
// bitcode (pocl_driver_build_binary: "you won't be able to rebuild it", which Luz never does).
//
// The rewrite drops program.bc for an empty marker file (PoCL asserts that a root entry is not
// empty) and gives the program a build hash of its own, derived from Luz's cache key: PoCL
// unpacks by that hash, and the folder of the original hash still holds the program.bc that the
// source build left there, which PoCL would read back.
#pragma once

#include "cl/sha256.h"

#include <span>
#include <vector>

namespace luz {

// The binary without its bitcode, or an empty vector when it is not a PoCL binary of the format
// this knows, does not parse to its last byte, or lacks any kernel's generic work-group function
// (what PoCL runs without bitcode; without it PoCL would abort at the first launch). Then the
// caller keeps the binary as it is: the rewrite only ever saves time.
std::vector<unsigned char> pocl_binary_without_bitcode(std::span<const unsigned char> binary, const Digest& key);

}  // namespace luz
