#include "scene/obj/obj_cache.h"

#include <algorithm>
#include <filesystem>
#include <future>
#include <thread>

namespace luz {

namespace {

std::shared_ptr<const ObjImport> import(const ObjCache::File& f) {
    return std::make_shared<const ObjImport>(import_obj_file(f.path, f.key.crease_deg));
}

}  // namespace

ObjCache::File ObjCache::file(const std::string& path, double crease_deg) {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
    return File{Key{ec ? path : p.string(), crease_deg}, path};
}

void ObjCache::prefetch(const std::vector<File>& files) {
    std::vector<File> todo;
    for (const File& f : files)
        if (!entries_.count(f.key) &&
            std::none_of(todo.begin(), todo.end(), [&](const File& t) { return t.key == f.key; }))
            todo.push_back(f);
    if (todo.size() < 2) return;  // one file: get() reads it on the caller's thread
    const std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
    for (std::size_t first = 0; first < todo.size(); first += threads) {
        std::vector<std::pair<Key, std::future<std::shared_ptr<const ObjImport>>>> running;
        for (std::size_t i = first; i < std::min(todo.size(), first + threads); ++i) {
            const File f = todo[i];
            running.emplace_back(f.key, std::async(std::launch::async, [f] { return import(f); }));
        }
        for (auto& [k, f] : running) {
            Entry e;
            try {
                e.import = f.get();
            } catch (...) {
                e.error = std::current_exception();
            }
            entries_[k] = std::move(e);
        }
    }
}

const ObjImport& ObjCache::get(const File& file, bool* first) {
    auto it = entries_.find(file.key);
    if (it == entries_.end()) {
        Entry e;
        e.import = import(file);  // throws as before
        it = entries_.emplace(file.key, std::move(e)).first;
    }
    if (it->second.error) std::rethrow_exception(it->second.error);
    const bool was_seen = seen_.count(file.key) > 0;
    seen_[file.key] = true;
    if (first) *first = !was_seen;
    return *it->second.import;
}

}  // namespace luz
