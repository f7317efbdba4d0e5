#include "cl/program.h"

#include "cl/driver_settings.h"
#include "cl/error.h"
#include "cl/pocl_binary.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <system_error>

namespace luz {

namespace {

std::string build_log(cl_program program, cl_device_id device) {
    std::size_t size = 0;
    if (clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &size) != CL_SUCCESS || size == 0)
        return {};
    std::string log(size, '\0');
    if (clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, size, log.data(), nullptr) != CL_SUCCESS)
        return {};
    log.resize(std::strlen(log.c_str()));
    // Drivers pad logs with blank lines; keep the text, drop the trailing whitespace.
    while (!log.empty() && std::isspace(static_cast<unsigned char>(log.back()))) log.pop_back();
    return log;
}

std::string device_name(cl_device_id device) {
    std::size_t size = 0;
    if (clGetDeviceInfo(device, CL_DEVICE_NAME, 0, nullptr, &size) != CL_SUCCESS || size == 0) return "?";
    std::string s(size, '\0');
    if (clGetDeviceInfo(device, CL_DEVICE_NAME, size, s.data(), nullptr) != CL_SUCCESS) return "?";
    s.resize(std::strlen(s.c_str()));
    return s;
}

// The log of every device the program was built for.
std::vector<DeviceBuildLog> all_logs(cl_program program) {
    cl_uint count = 0;
    std::vector<DeviceBuildLog> logs;
    if (clGetProgramInfo(program, CL_PROGRAM_NUM_DEVICES, sizeof count, &count, nullptr) != CL_SUCCESS || count == 0)
        return logs;
    std::vector<cl_device_id> devices(count);
    if (clGetProgramInfo(program, CL_PROGRAM_DEVICES, count * sizeof(cl_device_id), devices.data(), nullptr) !=
        CL_SUCCESS)
        return logs;
    for (cl_device_id d : devices) logs.push_back({device_name(d), build_log(program, d)});
    return logs;
}

Program build_from_source(const Context& ctx, const std::string& source, const std::string& options) {
    const char* text = source.c_str();
    const std::size_t length = source.size();
    cl_int err = CL_SUCCESS;
    Program program(clCreateProgramWithSource(ctx.context(), 1, &text, &length, &err));
    check(err, "clCreateProgramWithSource");
    const cl_device_id device = ctx.device();
    err = clBuildProgram(program.get(), 1, &device, options.c_str(), nullptr, nullptr);
    if (err != CL_SUCCESS)
        throw ClBuildError(err, all_logs(program.get()), options.empty() ? std::string() : "options: " + options);
    return program;
}

// The binary of a built single-device program; empty when the driver gives none.
std::vector<unsigned char> program_binary(cl_program program) {
    std::size_t size = 0;
    check(clGetProgramInfo(program, CL_PROGRAM_BINARY_SIZES, sizeof size, &size, nullptr), "clGetProgramInfo",
          "CL_PROGRAM_BINARY_SIZES");
    std::vector<unsigned char> binary(size);
    if (size == 0) return binary;
    unsigned char* data = binary.data();
    check(clGetProgramInfo(program, CL_PROGRAM_BINARIES, sizeof data, &data, nullptr), "clGetProgramInfo",
          "CL_PROGRAM_BINARIES");
    return binary;
}

// A program from a cached binary, or nothing when the driver will not take it back.
Program build_from_binary(const Context& ctx, const std::vector<unsigned char>& binary, const std::string& options,
                          std::string& problem) {
    const cl_device_id device = ctx.device();
    const unsigned char* data = binary.data();
    const std::size_t size = binary.size();
    cl_int binary_status = CL_SUCCESS;
    cl_int err = CL_SUCCESS;
    Program program(clCreateProgramWithBinary(ctx.context(), 1, &device, &size, &data, &binary_status, &err));
    if (err != CL_SUCCESS || binary_status != CL_SUCCESS) {
        problem = std::string("the driver rejects it (clCreateProgramWithBinary: ") +
                  cl_error_name(err != CL_SUCCESS ? err : binary_status) + ")";
        return {};
    }
    err = clBuildProgram(program.get(), 1, &device, options.c_str(), nullptr, nullptr);
    if (err != CL_SUCCESS) {
        problem = std::string("the driver cannot build it (clBuildProgram: ") + cl_error_name(err) + ")";
        return {};
    }
    return program;
}

// The right to build one cache entry: an flock on <entry>.lock, held until destroyed. Several
// processes that miss the same entry at once (ctest -j, the MPI ranks of one node, a render
// beside a background builder) would each spend the whole build on the same binary; with the
// lock one builds and the others wait for it and load its binary. The lock files stay (a few
// empty files beside the entries): removing one while another process waits on it would let a
// third lock a new file of the same name and build beside it. No lock (a read-only cache
// folder) means building without one, as before.
class EntryBuildLock {
public:
    explicit EntryBuildLock(const std::filesystem::path& entry) {
        const std::string path = entry.string() + ".lock";
        std::error_code ec;
        std::filesystem::create_directories(entry.parent_path(), ec);  // a first entry makes its folder
        fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0) return;
        if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
        if (errno != EWOULDBLOCK) {
            release();
            return;
        }
        while (::flock(fd_, LOCK_EX) != 0)
            if (errno != EINTR) {
                release();
                return;
            }
    }
    ~EntryBuildLock() { release(); }
    EntryBuildLock(const EntryBuildLock&) = delete;
    EntryBuildLock& operator=(const EntryBuildLock&) = delete;

private:
    void release() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }
    int fd_ = -1;
};

// Lean binaries (pocl_binary.h) unless PoCL is to specialise work-group functions, which needs
// the bitcode; the key tells the two forms apart (its tag is in every key, PoCL's or not: only
// PoCL's binaries are ever rewritten).
bool keeps_binaries_lean() { return !pocl_specialises_work_groups(); }

}  // namespace

Digest program_cache_key(const Context& ctx, const std::string& source, const std::string& options) {
    const DeviceInfo& d = ctx.device_info();
    return cache_key({source, options, d.platform_name, d.platform_version, d.name, d.device_version, d.driver_version,
                      keeps_binaries_lean() ? "PoCL binaries without bitcode" : ""});
}

namespace {

// Where a program's binary is cached: its key and the entry's file in the cache folder.
struct CacheSlot {
    std::filesystem::path dir;
    Digest key{};
    std::filesystem::path file;
};

CacheSlot cache_slot(const Context& ctx, const std::filesystem::path& dir, const std::string& source,
                     const std::string& options) {
    CacheSlot slot{dir, program_cache_key(ctx, source, options), {}};
    slot.file = cache_entry_path(dir, slot.key);
    return slot;
}

// The cached binary into r, when there is a good one. problem says what was wrong with a bad
// one (empty for a plain miss).
bool load_cached(const Context& ctx, const CacheSlot& slot, const std::string& options, BuildResult& r,
                 std::string& problem) {
    CacheLoad entry = load_cache_entry(slot.file, slot.key);
    problem = entry.problem;
    if (entry.status != CacheLoad::Status::Ok) return false;
    r.program = build_from_binary(ctx, entry.binary, options, problem);
    if (!r.program) return false;
    r.from_cache = true;
    r.cache_file = slot.file.string();
    return true;
}

// A bad entry is deleted and reported, so that the rebuild (when there is one) replaces it.
void drop_bad_entry(const CacheSlot& slot, const std::string& problem, bool rebuilding, BuildResult& r) {
    std::error_code ec;
    std::filesystem::remove(slot.file, ec);
    r.warnings.push_back("program cache entry " + slot.file.string() + " was bad (" + problem + "); deleted it" +
                         (rebuilding ? " and rebuilt" : ""));
}

// The binary to cache for a program built from source. PoCL's is kept without its bitcode,
// which the next load would parse for nothing, once PoCL has taken it back (a few ms): were a
// PoCL to refuse it, every later render would rebuild from source and store the same refused
// entry again.
std::vector<unsigned char> binary_to_cache(const Context& ctx, const Program& program, const Digest& key,
                                           const std::string& options) {
    std::vector<unsigned char> binary = program_binary(program.get());
    if (keeps_binaries_lean())
        if (std::vector<unsigned char> lean = pocl_binary_without_bitcode(binary, key); !lean.empty()) {
            std::string refused;
            if (build_from_binary(ctx, lean, options, refused)) binary = std::move(lean);
        }
    return binary;
}

// Caches r's program; trouble storing it is a warning, never a failed build.
void store_built(const Context& ctx, const CacheSlot& slot, const std::string& options, BuildResult& r) {
    const std::vector<unsigned char> binary = binary_to_cache(ctx, r.program, slot.key, options);
    if (binary.empty()) return;
    const std::string trouble = store_cache_entry(slot.dir, slot.key, binary);
    if (trouble.empty())
        r.cache_file = slot.file.string();
    else
        r.warnings.push_back(trouble + "; the program is not cached");
}

}  // namespace

BuildResult build_program(const Context& ctx, const std::string& source, const std::string& options,
                          const CacheOptions& cache, const OnCacheMiss& miss) {
    const auto start = std::chrono::steady_clock::now();
    BuildResult r;
    auto finish = [&]() -> BuildResult {
        r.log = build_log(r.program.get(), ctx.device());
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return std::move(r);
    };

    std::string why_not;
    const std::optional<std::filesystem::path> dir = cache_dir(cache, why_not);
    // Only a reason worth telling: a folder that cannot be named, not --no-cache.
    if (!dir && cache.enabled) r.warnings.push_back(why_not);
    std::optional<CacheSlot> slot;
    if (dir) {
        slot = cache_slot(ctx, *dir, source, options);
        std::string problem;
        if (load_cached(ctx, *slot, options, r, problem)) return finish();
        if (!problem.empty()) drop_bad_entry(*slot, problem, miss.build, r);
        if (!miss.build) r.cache_file = slot->file.string();
    }
    if (!miss.build) return finish();

    if (miss.before_build) miss.before_build();
    std::optional<EntryBuildLock> lock;
    if (slot) {
        lock.emplace(slot->file);
        // Another process may have built the entry since the miss above, whether this one had to
        // wait for its lock or took it just after it was let go: look once more.
        std::string ignored;  // what another process wrote is checked like any entry
        if (load_cached(ctx, *slot, options, r, ignored)) return finish();
    }
    r.program = build_from_source(ctx, source, options);
    if (slot) store_built(ctx, *slot, options, r);
    return finish();
}

Kernel create_kernel(const Program& program, const char* name) {
    cl_int err = CL_SUCCESS;
    Kernel kernel(clCreateKernel(program.get(), name, &err));
    check(err, "clCreateKernel", name);
    return kernel;
}

}  // namespace luz
