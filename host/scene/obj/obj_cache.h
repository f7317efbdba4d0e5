// OBJ files that a JSON scene references, each read and converted once: a file placed by N
// objects (N copies of a model) is parsed once, keyed by its path and by the settings that
// change the conversion (the crease angle of computed normals); distinct files are imported on
// parallel threads before the objects are read in order.
#pragma once

#include "scene/obj/obj_import.h"

#include <exception>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace luz {

class ObjCache {
public:
    struct Key {
        std::string path;  // canonical, so that "a/../m.obj" and "m.obj" are one file
        double crease_deg;
        auto operator<=>(const Key&) const = default;
    };
    struct File {
        Key key;
        std::string path;  // as resolved against the JSON file's folder: what messages name
    };
    static File file(const std::string& path, double crease_deg);

    // Imports every key not yet held, several at once (one thread per hardware thread at
    // most). A file that fails keeps its error for get() to throw, so that errors still come
    // in the objects' order.
    void prefetch(const std::vector<File>& files);

    // The import of `file`, reading it now if prefetch did not; throws the import's UserError.
    // `first`: whether this is the first get() of the file (its warnings are reported once).
    const ObjImport& get(const File& file, bool* first = nullptr);

private:
    struct Entry {
        std::shared_ptr<const ObjImport> import;
        std::exception_ptr error;
    };
    std::map<Key, Entry> entries_;
    std::map<Key, bool> seen_;  // keys get() has returned
};

}  // namespace luz
