// A kernel with one error on a known line: the test finds the line by its marker below and
// expects the build log to name this file and that line.
__kernel void broken(__global float* out) {
    const int i = (int)get_global_id(0);
    out[i] = 1.0f;
    out[i] += undeclared_identifier;  // LUZ_BROKEN_LINE
}
