// A header without errors: its lines shift everything after the include, so a build log that
// names the right lines proves the #line markers after each fragment.
#pragma once

inline float ok_twice(float x) { return 2.0f * x; }
