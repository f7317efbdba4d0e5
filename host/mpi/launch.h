// Whether this process was started by mpirun as one rank of several: read from the launcher's
// environment before MPI starts (so that a plain `luz render` never initialises MPI, and a luz
// built without MPI can say so instead of rendering the image N times).
#pragma once

namespace luz::mpi {

struct Launch {
    int rank = 0, size = 1;
};

// OpenMPI's OMPI_COMM_WORLD_RANK/SIZE, else PMI_RANK/PMI_SIZE (MPICH, Slurm); size 1 without.
Launch launched();

// Built with MPI (configure found it).
bool built_with_mpi();

}  // namespace luz::mpi
