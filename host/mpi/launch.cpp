#include "mpi/launch.h"

#include <cstdlib>
#include <string>

namespace luz::mpi {

namespace {

int env_int(const char* name, int fallback) {
    const char* v = std::getenv(name);
    if (!v || !*v) return fallback;
    char* end = nullptr;
    const long n = std::strtol(v, &end, 10);
    return *end == '\0' && n >= 0 && n < (1L << 30) ? static_cast<int>(n) : fallback;
}

}  // namespace

Launch launched() {
    Launch l;
    if (std::getenv("OMPI_COMM_WORLD_SIZE")) {
        l.size = env_int("OMPI_COMM_WORLD_SIZE", 1);
        l.rank = env_int("OMPI_COMM_WORLD_RANK", 0);
    } else if (std::getenv("PMI_SIZE")) {
        l.size = env_int("PMI_SIZE", 1);
        l.rank = env_int("PMI_RANK", 0);
    }
    return l;
}

bool built_with_mpi() {
#ifdef LUZ_WITH_MPI
    return true;
#else
    return false;
#endif
}

}  // namespace luz::mpi
