#include "mpi/session.h"

#include "mpi/protocol.h"
#include "util/error.h"

#include <mpi.h>
#include <unistd.h>

#include <cstdio>

namespace luz::mpi {

Session::Session() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
        std::fprintf(stderr, "luz: MPI provides no MPI_THREAD_SERIALIZED support (level %d), which the render needs\n",
                     provided);
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    char name[MPI_MAX_PROCESSOR_NAME] = {};
    int length = 0;
    MPI_Get_processor_name(name, &length);
    host_.assign(name, static_cast<std::size_t>(length));
}

Session::~Session() { MPI_Finalize(); }

void Session::abort(int code) const {
    std::fflush(stderr);
    std::fflush(stdout);
    MPI_Abort(MPI_COMM_WORLD, code);
    _exit(code);  // MPI_Abort does not return; this is for the compiler
}

void Session::fail(const std::string& message) const {
    const std::string text = host_ + "\n" + message;
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kFailed, MPI_COMM_WORLD);
    // Rank 0 ends the job; until then this rank must neither exit (mpirun would report a
    // plain non-zero exit instead of the error) nor do anything else.
    int ignored = 0;
    MPI_Recv(&ignored, 1, MPI_INT, 0, kNever, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    _exit(2);
}

}  // namespace luz::mpi
