// Not a test: an LD_PRELOAD shim that logs every clBuildProgram of a process to $LUZ_CL_BUILD_LOG,
// one line each, so that a whole ctest run can say which programs it compiled, how often, for
// which test, and which of them two tests compiled at the same time (docs/testing.md, "What the
// suite costs"; tests/tools/build_log_summary.py reads the log).
//
//   LD_PRELOAD=build/libluz_cl_build_log.so LUZ_CL_BUILD_LOG=/tmp/builds.log ctest --test-dir build -j2
//
// A line: start and end (seconds since the epoch), "source" or "binary" (a program made from a
// cached binary also goes through clBuildProgram, quickly), a hash of the program's source and
// options (the same program has the same hash in every process), the process, its parent, and
// the test: the --gtest_filter of this process or of its parent (a `luz` subprocess started by a
// test), else the command line. Nothing in the product links it; it changes no result.
//
// With LUZ_CL_BUILD_DETAILS set as well, each build from source and each binaries step also
// writes "hash kind cpu-seconds options" to that file: the CPU time of the calling thread (PoCL
// compiles in it), which unlike the wall time above does not grow with the machine's load, and
// the options, which tell apart programs that differ only by one.
#include <CL/cl.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <unistd.h>

namespace {

typedef cl_int (*build_fn)(cl_program, cl_uint, const cl_device_id*, const char*, void(CL_CALLBACK*)(cl_program, void*),
                           void*);

double now(void) {
    struct timeval tv;
    gettimeofday(&tv, NULL);
    return (double)tv.tv_sec + (double)tv.tv_usec * 1e-6;
}

uint64_t fnv1a(uint64_t h, const char* s, size_t n) {
    for (size_t i = 0; i < n; ++i) h = (h ^ (unsigned char)s[i]) * 1099511628211ull;
    return h;
}

/* The command line of a process (NULs turned into spaces) into buf. */
void cmdline(pid_t pid, char* buf, size_t size) {
    char path[64];
    snprintf(path, sizeof path, "/proc/%d/cmdline", (int)pid);
    buf[0] = 0;
    int fd = open(path, O_RDONLY);
    if (fd < 0) return;
    ssize_t n = read(fd, buf, size - 1);
    close(fd);
    if (n <= 0) return;
    for (ssize_t i = 0; i < n; ++i)
        if (buf[i] == 0 || buf[i] == '\n' || buf[i] == '\t') buf[i] = ' ';
    buf[n] = 0;
}

/* The test's name: the value of --gtest_filter= in this process's or its parent's command line. */
void test_name(char* out, size_t size) {
    char buf[4096];
    pid_t pids[2] = {getpid(), getppid()};
    for (int i = 0; i < 2; ++i) {
        cmdline(pids[i], buf, sizeof buf);
        const char* f = strstr(buf, "--gtest_filter=");
        if (f) {
            f += strlen("--gtest_filter=");
            size_t n = strcspn(f, " ");
            if (n >= size) n = size - 1;
            memcpy(out, f, n);
            out[n] = 0;
            return;
        }
    }
    cmdline(getpid(), buf, sizeof buf);
    snprintf(out, size, "%.200s", buf);
}

// The OpenCL library's own function: the next definition after this shim, or, where the library
// was loaded RTLD_LOCAL by dlopen (Python's extension module) and so is not in the global scope
// RTLD_NEXT searches, the loaded library's.
void* real_symbol(const char* name) {
    if (void* f = dlsym(RTLD_NEXT, name)) return f;
    void* lib = dlopen("libOpenCL.so.1", RTLD_NOW | RTLD_NOLOAD);
    if (!lib) lib = dlopen("libOpenCL.so.1", RTLD_NOW);
    void* f = lib ? dlsym(lib, name) : nullptr;
    if (!f) {
        fprintf(stderr, "cl_build_log: no %s to call\n", name);
        abort();
    }
    return f;
}

typedef cl_int (*info_fn)(cl_program, cl_program_info, size_t, void*, size_t*);

info_fn real_info() {
    static info_fn real = nullptr;
    if (!real) real = reinterpret_cast<info_fn>(real_symbol("clGetProgramInfo"));
    return real;
}

// The program's source and options as one hash: the same program has the same hash everywhere.
uint64_t program_hash(cl_program program, const char* options, bool* from_source) {
    size_t source_size = 0;
    real_info()(program, CL_PROGRAM_SOURCE, 0, nullptr, &source_size);
    uint64_t h = 1469598103934665603ull;
    *from_source = source_size > 1;
    if (*from_source) {
        char* source = static_cast<char*>(malloc(source_size));
        if (source && real_info()(program, CL_PROGRAM_SOURCE, source_size, source, nullptr) == CL_SUCCESS)
            h = fnv1a(h, source, source_size);
        free(source);
    }
    if (options) h = fnv1a(h, options, strlen(options));
    return h;
}

void log_line(double start, double end, const char* kind, uint64_t h, cl_int err) {
    const char* log = getenv("LUZ_CL_BUILD_LOG");
    if (!log || !*log) return;
    char name[512];
    test_name(name, sizeof name);
    char line[1024];
    int n = snprintf(line, sizeof line, "%.3f %.3f %s %016llx %d %d %d %s\n", start, end, kind, (unsigned long long)h,
                     (int)getpid(), (int)getppid(), (int)err, name);
    int fd = open(log, O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
        if (n > 0) (void)!write(fd, line, (size_t)(n < (int)sizeof line ? n : (int)sizeof line - 1));
        close(fd);
    }
}

// The calling thread's CPU time, user and system (RUSAGE_THREAD: Linux).
double thread_cpu(void) {
    struct rusage ru;
    if (getrusage(RUSAGE_THREAD, &ru) != 0) return 0;
    return (double)ru.ru_utime.tv_sec + (double)ru.ru_utime.tv_usec * 1e-6 + (double)ru.ru_stime.tv_sec +
           (double)ru.ru_stime.tv_usec * 1e-6;
}

// "hash kind cpu-seconds options" to $LUZ_CL_BUILD_DETAILS (when set).
void log_details(uint64_t h, const char* kind, double cpu, const char* options) {
    const char* log = getenv("LUZ_CL_BUILD_DETAILS");
    if (!log || !*log) return;
    const size_t n = options ? strlen(options) : 0;
    char* line = static_cast<char*>(malloc(n + 64));
    if (!line) return;
    const int len =
        snprintf(line, n + 64, "%016llx %s %.3f %s\n", (unsigned long long)h, kind, cpu, options ? options : "");
    int fd = open(log, O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
        if (len > 0) (void)!write(fd, line, (size_t)len);
        close(fd);
    }
    free(line);
}

// The options of the last build of each program (PoCL compiles the work-group functions when
// the binaries are first asked for: the second half of a cold build).
struct Built {
    cl_program program;
    uint64_t hash;
    const char* options;  // a copy, for the details log (never freed: a few per process)
};
Built g_built[64];
int g_next = 0;

}  // namespace

extern "C" CL_API_ENTRY cl_int CL_API_CALL clBuildProgram(cl_program program, cl_uint num_devices,
                                                          const cl_device_id* devices, const char* options,
                                                          void(CL_CALLBACK* notify)(cl_program, void*),
                                                          void* user_data) {
    static build_fn real = nullptr;
    if (!real) real = reinterpret_cast<build_fn>(real_symbol("clBuildProgram"));
    const double start = now(), cpu = thread_cpu();
    const cl_int err = real(program, num_devices, devices, options, notify, user_data);
    const double end = now(), cpu_end = thread_cpu();
    if (!getenv("LUZ_CL_BUILD_LOG")) return err;
    bool from_source = false;
    const uint64_t h = program_hash(program, options, &from_source);
    const char* copy = strdup(options ? options : "");
    g_built[__atomic_fetch_add(&g_next, 1, __ATOMIC_RELAXED) % 64] = Built{program, h, copy};
    log_line(start, end, from_source ? "source" : "binary", h, err);
    if (from_source) log_details(h, "source", cpu_end - cpu, copy);
    return err;
}

extern "C" CL_API_ENTRY cl_int CL_API_CALL clGetProgramInfo(cl_program program, cl_program_info param, size_t size,
                                                            void* value, size_t* size_ret) {
    const double start = now(), cpu = thread_cpu();
    const cl_int err = real_info()(program, param, size, value, size_ret);
    const double end = now(), cpu_end = thread_cpu();
    // Only the calls that compiled something (a cold program's binaries), not every query.
    if ((param == CL_PROGRAM_BINARY_SIZES || param == CL_PROGRAM_BINARIES) && end - start > 0.05 &&
        getenv("LUZ_CL_BUILD_LOG")) {
        uint64_t h = 0;
        const char* options = "";
        for (const Built& b : g_built)
            if (b.program == program) h = b.hash, options = b.options;
        log_line(start, end, "binaries", h, err);
        log_details(h, "binaries", cpu_end - cpu, options);
    }
    return err;
}
