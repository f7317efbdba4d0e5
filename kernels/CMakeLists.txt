# kernel embedding: filled in with the kernels
