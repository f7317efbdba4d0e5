// Helpers of the host stage tests, included inside each test file's namespace after the stages
// (test_stages_host.cpp compiles them with the feature gates on, test_stages_off.cpp off, each in
// a namespace of its own): no include guard, on purpose.

#include "engine/stage_basics.h"
