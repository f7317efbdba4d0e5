// The smallest useful kernel: c = a + b. Used by the end-to-end launch test, the cache tests
// (a program from a cached binary must still compute this) and the start-up measurement.
__kernel void vector_add(__global const float* a, __global const float* b, __global float* c, int n) {
    const int i = (int)get_global_id(0);
    if (i < n) c[i] = a[i] + b[i];
}
