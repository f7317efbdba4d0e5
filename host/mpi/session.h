// MPI for one `luz render` across ranks: started (MPI_Init_thread, serialized: rank 0's
// coordinator thread and a worker's device threads take turns) and finished with the object;
// what every rank needs of it. Only built with MPI (LUZ_WITH_MPI).
#pragma once

#include <string>

namespace luz::mpi {

class Session {
public:
    Session();
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    const std::string& host() const { return host_; }

    // Rank 0: ends every rank with this exit code (after its message is out).
    [[noreturn]] void abort(int code) const;

    // A worker's error, sent to rank 0, which names this rank and host and ends the job; this
    // rank waits for that end (it never returns).
    [[noreturn]] void fail(const std::string& message) const;

private:
    int rank_ = 0, size_ = 1;
    std::string host_;
};

}  // namespace luz::mpi
