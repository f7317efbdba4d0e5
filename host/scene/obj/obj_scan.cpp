#include "scene/obj/obj_scan.h"

#include "scene/lexing.h"
#include "scene/limits.h"
#include "scene/line_scanner.h"
#include "util/error.h"

#include <array>
#include <charconv>
#include <limits>
#include <unordered_map>

namespace luz {

namespace {

// Statements that describe nothing Luz draws: accepted and ignored (one warning per kind).
constexpr std::array kIgnoredFreeForm = {"cstype", "deg",  "bmat", "step", "curv", "curv2", "surf", "parm",
                                         "trim",   "hole", "scrv", "sp",   "end",  "con",   "vp"};
constexpr std::array kIgnoredDisplay = {"mg",         "lod",       "bevel", "c_interp", "d_interp", "usemap", "maplib",
                                        "shadow_obj", "trace_obj", "ctech", "stech",    "call",     "csh"};

template <std::size_t N>
bool one_of(std::string_view kw, const std::array<const char*, N>& list) {
    for (const char* s : list) {
        if (kw == s) return true;
    }
    return false;
}

class Scanner {
public:
    Scanner(std::string_view text, const std::string& source) : lines_(text), source_(source) {}

    ObjScan run() {
        while (lines_.next_line()) {
            const std::string_view kw = lines_.token();
            if (kw.empty()) continue;
            statement(kw);
            if (lines_.had_comment()) out_.trailing_comments = true;
        }
        if (ignored_free_form_) warn(0, "free-form geometry (curves, surfaces) is ignored; only polygons are drawn");
        if (ignored_lines_) warn(0, "line (l) and point (p) elements are ignored; only faces are drawn");
        return std::move(out_);
    }

private:
    [[noreturn]] void fail(const std::string& message) const { throw UserError(source_, lines_.line(), message); }
    void warn(int line, const std::string& message) {
        out_.warnings.push_back(UserError::located(source_, line, message));
    }

    // Exactly between min and max numbers, the rest of the line empty.
    int numbers(std::string_view kw, int min, int max, Magnitude magnitude = Magnitude::Float) {
        int n = 0;
        for (std::string_view t = lines_.token(); !t.empty(); t = lines_.token()) {
            if (t == "\\") fail("line continuation with '\\' is not supported");
            double v = 0.0;
            const NumberStatus st = parse_double(t, v, magnitude);
            if (st != NumberStatus::Ok) fail(std::string(kw) + ": " + quote_token(t) + " " + describe(st));
            ++n;
        }
        if (n < min || n > max) {
            const std::string want =
                min == max ? std::to_string(min) : std::to_string(min) + " to " + std::to_string(max);
            fail(std::string(kw) + ": expected " + want + " numbers, got " + std::to_string(n));
        }
        return n;
    }

    // One index of a face/line/point reference: 1-based, or negative (relative to the end).
    void index(std::string_view text, std::size_t defined, const char* what, std::size_t vertex) {
        if (text == "\\") fail("line continuation with '\\' is not supported");
        long long i = 0;
        if (!parse_int(text, -(1LL << 40), 1LL << 40, i) || i == 0) {
            fail("vertex " + std::to_string(vertex) + ": " + quote_token(text) + " is not a valid " + what +
                 " index (a non-zero integer)");
        }
        const long long resolved = i > 0 ? i : static_cast<long long>(defined) + i + 1;
        if (resolved < 1 || resolved > static_cast<long long>(defined)) {
            fail("vertex " + std::to_string(vertex) + ": " + what + " index " + std::to_string(i) +
                 " is out of range (" + std::to_string(defined) + " " + what + (defined == 1 ? "" : "s") +
                 " defined before this line)");
        }
    }

    // "v", "v/vt", "v//vn" or "v/vt/vn"
    void reference(std::string_view ref, std::size_t vertex, bool positions_only) {
        const std::size_t s1 = ref.find('/');
        index(ref.substr(0, s1), out_.positions, "position", vertex);
        if (s1 == std::string_view::npos) return;
        if (positions_only)
            fail("vertex " + std::to_string(vertex) + ": " + quote_token(ref) + " is not a valid reference");
        const std::size_t s2 = ref.find('/', s1 + 1);
        const std::string_view vt =
            ref.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
        if (s2 == std::string_view::npos) {
            index(vt, out_.uvs, "texture coordinate", vertex);
            return;
        }
        if (!vt.empty()) index(vt, out_.uvs, "texture coordinate", vertex);
        const std::string_view vn = ref.substr(s2 + 1);
        if (vn.find('/') != std::string_view::npos)
            fail("vertex " + std::to_string(vertex) + ": " + quote_token(ref) + " has too many '/'");
        index(vn, out_.normals, "normal", vertex);
    }

    void face() {
        std::size_t n = 0;
        for (std::string_view t = lines_.token(); !t.empty(); t = lines_.token()) {
            ++n;
            if (n > limits::kMaxPolygonVertices) {
                fail("face has more than " + std::to_string(limits::kMaxPolygonVertices) + " vertices");
            }
            reference(t, n, false);
        }
        if (n < 3) fail("face needs at least 3 vertices, got " + std::to_string(n));
        out_.face_lines.push_back(lines_.line());
        out_.face_sizes.push_back(static_cast<std::uint16_t>(n));
        out_.face_material.push_back(current_material_);
        out_.face_smoothing.push_back(current_smoothing_);
    }

    // "s N" or "s off"; N = 0 is off too. Group numbers are names: only equal ones smooth together.
    void smoothing_group() {
        const std::string_view t = lines_.token();
        if (t.empty()) fail("s: missing the smoothing group (a number, or off)");
        long long number = 0;
        if (t == "off") {
            current_smoothing_ = -1;
        } else if (parse_int(t, 0, std::numeric_limits<long long>::max(), number)) {
            const int next = static_cast<int>(smoothing_index_.size()) + 1;
            current_smoothing_ = number == 0 ? -1 : smoothing_index_.try_emplace(number, next).first->second;
        } else {
            fail("s: " + quote_token(t) + " is not a smoothing group (a number, or off)");
        }
        if (!lines_.token().empty()) fail("s: expected one smoothing group");
    }

    void statement(std::string_view kw) {
        if (kw == "v") {
            numbers(kw, 3, 7);
            ++out_.positions;
        } else if (kw == "vn") {
            numbers(kw, 3, 3, Magnitude::Any);  // normalised on import
            ++out_.normals;
        } else if (kw == "vt") {
            numbers(kw, 1, 3);
            ++out_.uvs;
        } else if (kw == "f") {
            face();
        } else if (kw == "l" || kw == "p") {
            std::size_t n = 0;
            for (std::string_view t = lines_.token(); !t.empty(); t = lines_.token()) {
                ++n;
                // "l" may carry texture coordinates (v/vt); only positions are checked strictly.
                const std::size_t slash = t.find('/');
                index(t.substr(0, slash), out_.positions, "position", n);
            }
            if (n == 0) fail(std::string(kw) + ": needs at least one vertex");
            ignored_lines_ = true;
        } else if (kw == "usemtl") {
            const std::string_view name = lines_.rest_trimmed();
            if (name.empty()) fail("usemtl: missing material name");
            const std::string key(name);
            const auto [it, inserted] = material_index_.try_emplace(key, static_cast<int>(out_.material_names.size()));
            if (inserted) {
                out_.material_names.push_back(key);
                out_.material_lines.push_back(lines_.line());
            }
            current_material_ = it->second;
        } else if (kw == "mtllib") {
            bool any = false;
            for (std::string_view t = lines_.token(); !t.empty(); t = lines_.token()) {
                out_.mtllibs.push_back({std::string(t), lines_.line()});
                any = true;
            }
            if (!any) fail("mtllib: missing file name");
        } else if (kw == "s") {
            smoothing_group();
        } else if (kw == "g" || kw == "o") {
            // group and object names: nothing Luz uses
        } else if (one_of(kw, kIgnoredFreeForm)) {
            ignored_free_form_ = true;
        } else if (one_of(kw, kIgnoredDisplay)) {
            // display and render attributes of other renderers
        } else {
            fail("unknown keyword " + quote_token(kw));
        }
    }

    LineScanner lines_;
    const std::string& source_;
    ObjScan out_;
    std::unordered_map<std::string, int> material_index_;
    int current_material_ = -1;
    std::unordered_map<long long, int> smoothing_index_;  // group number -> index (from 1)
    int current_smoothing_ = 0;                           // the implicit group before any `s`
    bool ignored_free_form_ = false;
    bool ignored_lines_ = false;
};

}  // namespace

ObjScan scan_obj(std::string_view text, const std::string& source) {
    reject_nul_bytes(text, source);
    return Scanner(text, source).run();
}

}  // namespace luz
