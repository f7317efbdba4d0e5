// The include expander (see kernel_source.h for its rules).
#include "cl/kernel_source.h"

#include "util/error.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string_view>

namespace luz {

namespace {

// An include graph whose expansion grows past this is a mistake, not a kernel.
constexpr std::size_t max_source_bytes = 64u << 20;
constexpr std::string_view root_prefix = "kernels/";

// "kernels/a/../b/./c.h" -> "kernels/b/c.h"; nothing when the path leaves kernels/ or is absolute.
std::optional<std::string> normalise(std::string_view path) {
    if (path.empty() || path.front() == '/') return std::nullopt;
    std::vector<std::string_view> parts;
    while (!path.empty()) {
        const std::size_t slash = path.find('/');
        const std::string_view part = path.substr(0, slash);
        path = slash == std::string_view::npos ? std::string_view() : path.substr(slash + 1);
        if (part.empty() || part == ".") continue;
        if (part == "..") {
            if (parts.size() <= 1) return std::nullopt;  // would leave kernels/
            parts.pop_back();
            continue;
        }
        parts.push_back(part);
    }
    if (parts.size() < 2 || parts.front() != "kernels") return std::nullopt;
    std::string out;
    for (std::string_view p : parts) out.append(out.empty() ? "" : "/").append(p);
    return out;
}

std::string folder_of(const std::string& name) { return name.substr(0, name.rfind('/') + 1); }

// A preprocessor directive: its word ("include", "if", ...) and what follows it.
struct Directive {
    std::string_view word, rest;
};

std::optional<Directive> directive(std::string_view line) {
    auto skip_space = [](std::string_view& s) {
        while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    };
    skip_space(line);
    if (line.empty() || line.front() != '#') return std::nullopt;
    line.remove_prefix(1);
    skip_space(line);
    std::size_t n = 0;
    while (n < line.size() && (std::isalpha(static_cast<unsigned char>(line[n])) || line[n] == '_')) ++n;
    Directive d{line.substr(0, n), line.substr(n)};
    skip_space(d.rest);
    return d;
}

// The path of `#include "path"`, when the rest of the directive is that.
std::optional<std::string_view> quoted_path(std::string_view rest) {
    if (rest.size() < 2 || rest.front() != '"') return std::nullopt;
    const std::size_t end = rest.find('"', 1);
    if (end == std::string_view::npos || end == 1) return std::nullopt;
    return rest.substr(1, end - 1);
}

bool is_pragma_once(const Directive& d) {
    if (d.word != "pragma") return false;
    std::string_view r = d.rest;
    if (!r.starts_with("once")) return false;
    r.remove_prefix(4);
    return r.find_first_not_of(" \t\r") == std::string_view::npos ||
           r.substr(r.find_first_not_of(" \t\r")).starts_with("//");
}

// Whether the line ends inside a /* */ comment, given whether it started in one. String and
// character literals are skipped so that "/*" inside them opens nothing.
bool ends_in_comment(std::string_view line, bool in_comment) {
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (in_comment) {
            if (line[i] == '*' && i + 1 < line.size() && line[i + 1] == '/') in_comment = false, ++i;
        } else if (line[i] == '/' && i + 1 < line.size() && line[i + 1] == '/') {
            return false;
        } else if (line[i] == '/' && i + 1 < line.size() && line[i + 1] == '*') {
            in_comment = true, ++i;
        } else if (line[i] == '"' || line[i] == '\'') {
            const char quote = line[i];
            for (++i; i < line.size() && line[i] != quote; ++i)
                if (line[i] == '\\') ++i;
        }
    }
    return in_comment;
}

std::string guard_macro(const std::string& name) {
    std::string g = "LUZ_ONCE_";
    for (char c : name) g.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
    return g;
}

class Assembler {
public:
    explicit Assembler(const KernelFiles& files) : files_(files) {}

    void entry(const std::string& name, std::string& out) {
        const std::string* text = text_of(name);
        if (!text) missing(files_.location(name) + ": no such kernel file");
        out.append("#line 1 \"").append(name).append("\"\n");
        expand(name, *text, false, out);
    }

private:
    [[noreturn]] void missing(const std::string& message) const {
        if (files_.on_disk()) throw UserError(message);
        throw InternalError(message + " (not in the embedded kernel table: is it listed in kernels/CMakeLists.txt?)");
    }
    // Bad kernel text: the user's when it came from LUZ_KERNEL_DIR, a broken build otherwise.
    [[noreturn]] void bad_text(const std::string& message) const {
        if (files_.on_disk()) throw UserError(message);
        throw InternalError(message);
    }

    // The file an include names: beside the includer first, then under kernels/. Nothing when
    // there is none and the include is conditional: like a preprocessor, the assembler cannot
    // know whether that #if is taken (compat.h includes host-only headers that way), so it
    // leaves the line to the compiler, which reports it with the right file and line if it is.
    std::optional<std::string> resolve(const std::string& includer, unsigned line, std::string_view path,
                                       bool conditional) {
        std::vector<std::string> tried;
        for (const std::string& base : {folder_of(includer), std::string(root_prefix)}) {
            const std::optional<std::string> name = normalise(base + std::string(path));
            if (!name || std::find(tried.begin(), tried.end(), *name) != tried.end()) continue;
            tried.push_back(*name);
            if (text_of(*name)) return *name;
        }
        if (conditional) return std::nullopt;
        std::string looked;
        for (const std::string& t : tried) looked.append(looked.empty() ? "" : ", ").append(files_.location(t));
        missing(files_.location(includer) + ":" + std::to_string(line) + ": #include \"" + std::string(path) +
                "\": no such kernel file" +
                (looked.empty() ? " (the path leaves kernels/)" : " (looked for " + looked + ")"));
    }

    // The file's text, read once; null when there is no such file.
    const std::string* text_of(const std::string& name) {
        auto it = texts_.find(name);
        if (it == texts_.end()) it = texts_.emplace(name, files_.read(name)).first;
        return it->second ? &*it->second : nullptr;
    }

    // conditional: this file was reached through an include inside an #if block somewhere.
    void expand(const std::string& name, const std::string& text, bool conditional, std::string& out) {
        stack_.push_back(name);
        if (!conditional) complete_.insert(name);
        int depth = 0;  // #if nesting inside this file
        bool in_comment = false;
        unsigned line_no = 0;
        for (std::size_t at = 0; at < text.size();) {
            const std::size_t eol = text.find('\n', at);
            const std::size_t end = eol == std::string::npos ? text.size() : eol;
            const std::string_view line(text.data() + at, end - at);
            at = end + 1;
            ++line_no;

            const bool started_in_comment = in_comment;
            in_comment = ends_in_comment(line, in_comment);
            const std::optional<Directive> d = started_in_comment ? std::nullopt : directive(line);
            if (d && (d->word == "if" || d->word == "ifdef" || d->word == "ifndef")) ++depth;
            if (d && d->word == "endif" && depth > 0) --depth;

            if (d && is_pragma_once(*d)) {
                out.append("\n");  // the fragment's guard does its work
                continue;
            }
            const std::optional<std::string_view> path =
                d && d->word == "include" ? quoted_path(d->rest) : std::nullopt;
            if (!path) {
                out.append(line).append("\n");
                continue;
            }
            // The line is replaced, so a block comment it opens would be lost with it.
            if (in_comment)
                bad_text(files_.location(name) + ":" + std::to_string(line_no) +
                         ": a block comment opens on an #include line; start it on a line of its own");
            const bool here_conditional = conditional || depth > 0;
            const std::optional<std::string> found = resolve(name, line_no, *path, here_conditional);
            if (!found) {
                out.append(line).append("\n");
                continue;
            }
            const std::string& target = *found;
            const bool on_stack = std::find(stack_.begin(), stack_.end(), target) != stack_.end();
            if (on_stack || complete_.count(target)) {
                // Already in the source where it is certainly seen (or being expanded: a cycle).
                out.append("// ").append(line).append(" (already included)\n");
                continue;
            }
            const std::string guard = guard_macro(target);
            out.append("#ifndef ").append(guard).append("\n#define ").append(guard).append("\n");
            out.append("#line 1 \"").append(target).append("\"\n");
            expand(target, *text_of(target), here_conditional, out);
            out.append("#endif\n#line ").append(std::to_string(line_no + 1)).append(" \"").append(name).append("\"\n");
            if (out.size() > max_source_bytes)
                throw UserError(files_.location(entry_name()) + ": the kernel source grows past " +
                                std::to_string(max_source_bytes >> 20) + " MiB through its includes");
        }
        stack_.pop_back();
    }

    const std::string& entry_name() const { return stack_.front(); }

    const KernelFiles& files_;
    std::vector<std::string> stack_;                           // files being expanded, outermost first
    std::set<std::string> complete_;                           // files expanded where no #if can hide them
    std::map<std::string, std::optional<std::string>> texts_;  // files looked up so far
};

}  // namespace

std::string assemble_kernel_source(const std::string& entry, const KernelFiles& files) {
    const std::optional<std::string> name = normalise(entry);
    if (!name) throw InternalError("kernel entry \"" + entry + "\" is not a path under kernels/");
    std::string out;
    Assembler(files).entry(*name, out);
    return out;
}

std::string assemble_kernel_source(const std::string& entry) {
    return assemble_kernel_source(entry, KernelFiles::from_environment());
}

}  // namespace luz
