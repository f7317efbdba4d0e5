// tinyobjloader's implementation, compiled into luz_scene (with TINYOBJLOADER_USE_DOUBLE, set
// for the whole library in CMakeLists.txt) rather than linked from Debian's shared library: so
// that the fuzz build instruments it too (a bug in it is a bug in Luz's OBJ loading), and so
// that every translation unit agrees on real_t = double.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
