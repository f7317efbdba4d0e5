// Deliberately broken copies of kernels/ (a known bug each), for tests that must fail on a broken
// kernel: `luz verify` through LUZ_KERNEL_DIR, and the cross-checks themselves. Each mutation
// names one line of one kernel file and what it becomes; applying it checks that the line is
// there, so a change to the kernels that moves it fails loudly instead of testing nothing.
#pragma once

#include "scene/scene.h"

#include <ostream>
#include <string>
#include <vector>

namespace luz::test {

struct Mutation {
    std::string name;  // e.g. "phong_sign"
    std::string file;  // under kernels/, e.g. "shade/lighting.h"
    std::string from;  // text that must occur exactly once (spaces and line breaks aside)
    std::string to;
    std::string scene;  // where it shows: a catalogue scene (tests/util/scenes.h), or a .json file
                        // relative to LUZ_SOURCE_DIR (a bug that shows only on a scene the
                        // catalogue does not hold, as a ground sphere of radius 1e4)
    std::string what;   // the bug, in words
};

const std::vector<Mutation>& mutations();
inline void PrintTo(const Mutation& m, std::ostream* os) { *os << m.name; }  // GoogleTest's name for it
const Mutation& mutation(const std::string& name);

// The mutation's scene: its file relative to LUZ_SOURCE_DIR, and the scene loaded as the
// catalogue loads it.
std::string mutation_scene_path(const Mutation& m);
Scene load_mutation_scene(const Mutation& m);

// text with m.from replaced by m.to. m.from is matched with spaces, tabs and line breaks ignored
// on both sides (a reformatted kernel still matches), and must occur exactly once: otherwise
// throws std::runtime_error naming the mutation and its file.
std::string apply_mutation(std::string text, const Mutation& m);

// A copy of LUZ_SOURCE_DIR/kernels with the mutation applied, under
// LUZ_TEST_OUTPUT_DIR/broken-kernels/<Suite>.<Test>.<name>/kernels (made afresh: a folder of the
// running test's own); returns that folder. Throws std::runtime_error when the text to replace
// is not there exactly once.
std::string broken_kernels(const Mutation& m);

}  // namespace luz::test
