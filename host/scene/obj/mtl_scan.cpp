#include "scene/obj/mtl_scan.h"

#include "scene/lexing.h"
#include "scene/line_scanner.h"
#include "util/error.h"

#include <set>
#include <sstream>

namespace luz {

namespace {

bool is_texture_keyword(std::string_view kw) {
    return kw.rfind("map_", 0) == 0 || kw == "bump" || kw == "disp" || kw == "decal" || kw == "refl" || kw == "norm";
}

class Scanner {
public:
    Scanner(std::string_view text, const std::string& source) : lines_(text), source_(source) {}

    MtlScan run() {
        while (lines_.next_line()) {
            const std::string_view kw = lines_.token();
            if (kw.empty()) continue;
            statement(kw);
        }
        if (!unknown_.empty()) {
            std::string list;
            for (const auto& k : unknown_) list += (list.empty() ? "" : ", ") + quote_token(k);
            out_.warnings.push_back(UserError::located(source_, 0, "ignored unknown statements: " + list));
        }
        if (orphan_line_ > 0) {
            out_.warnings.push_back(
                UserError::located(source_, orphan_line_, "statement before any newmtl is ignored"));
        }
        return std::move(out_);
    }

private:
    [[noreturn]] void fail(const std::string& message) const { throw UserError(source_, lines_.line(), message); }

    // The numbers of the rest of the line: between min and max of them, each in [lo, hi].
    int numbers(std::string_view kw, int min, int max, double lo, double hi, Magnitude magnitude = Magnitude::Float) {
        int n = 0;
        for (std::string_view t = lines_.token(); !t.empty(); t = lines_.token()) {
            double v = 0.0;
            const NumberStatus st = parse_double(t, v, magnitude);
            if (st != NumberStatus::Ok) fail(std::string(kw) + ": " + quote_token(t) + " " + describe(st));
            if (v < lo || v > hi) {
                std::ostringstream range;
                if (hi > 1e300)
                    range << "must be >= " << lo;
                else
                    range << "must be in [" << lo << ", " << hi << "]";
                fail(std::string(kw) + ": " + quote_token(t) + " is out of range (" + range.str() + ")");
            }
            ++n;
        }
        if (n < min || n > max) {
            const std::string want =
                min == max ? std::to_string(min) : std::to_string(min) + " or " + std::to_string(max);
            fail(std::string(kw) + ": expected " + want + " numbers, got " + std::to_string(n));
        }
        return n;
    }

    // "Ka r g b" or "Ka r" (grey); the spectral and CIE XYZ forms are not supported.
    bool colour(std::string_view kw) {
        const std::string_view rest = lines_.rest();
        if (rest.find("spectral") != std::string_view::npos || rest.find("xyz") != std::string_view::npos) {
            fail(std::string(kw) + ": spectral and xyz colours are not supported; give r g b");
        }
        const int n = numbers(kw, 1, 3, 0.0, 1e308);
        if (n == 2) fail(std::string(kw) + ": expected 1 or 3 numbers, got 2");
        return n == 1;
    }

    // The material statements apply to; before any newmtl, a scratch one that is dropped
    // (as tinyobjloader drops them).
    MtlFacts* current() {
        if (out_.materials.empty()) {
            if (orphan_line_ == 0) orphan_line_ = lines_.line();
            return &orphan_;
        }
        return &out_.materials.back();
    }

    void statement(std::string_view kw) {
        if (kw == "newmtl") {
            const std::string_view name = lines_.rest_trimmed();
            if (name.empty()) fail("newmtl: missing material name");
            MtlFacts f;
            f.name = std::string(name);
            f.line = lines_.line();
            out_.materials.push_back(std::move(f));
            return;
        }
        MtlFacts* m = current();
        if (kw == "Ka")
            m->grey_ka = colour(kw), m->has_ka = true;
        else if (kw == "Kd")
            m->grey_kd = colour(kw);
        else if (kw == "Ks")
            m->grey_ks = colour(kw);
        else if (kw == "Ke")
            m->grey_ke = colour(kw);
        else if (kw == "Tf" || kw == "Kt")
            m->grey_tf = colour(kw), m->has_tf = true;
        else if (kw == "Ns")
            numbers(kw, 1, 1, 0.0, 1e308);
        else if (kw == "Ni")
            numbers(kw, 1, 1, 0.0, 1e308), m->has_ni = true;
        else if (kw == "d") {
            // tinyobjloader would read "-halo" as the number 0 (fully transparent).
            if (lines_.rest().find("-halo") != std::string_view::npos) fail("d: the -halo form is not supported");
            numbers(kw, 1, 1, 0.0, 1.0);
            m->has_dissolve = true;
        } else if (kw == "Tr") {
            numbers(kw, 1, 1, 0.0, 1.0);
            m->has_dissolve = true;
        } else if (kw == "illum") {
            const std::string_view t = lines_.token();
            long long v = 0;
            if (!parse_int(t, 0, 10, v)) fail("illum: " + quote_token(t) + " is not an illumination model (0 to 10)");
            if (!lines_.token().empty()) fail("illum: expected one number");
        } else if (kw == "sharpness" || kw == "Pr" || kw == "Pm" || kw == "Ps" || kw == "Pc" || kw == "Pcr" ||
                   kw == "aniso" || kw == "anisor") {
            numbers(kw, 1, 3, -1e308, 1e308, Magnitude::Any);  // ignored
        } else if (is_texture_keyword(kw)) {
            std::string_view last, t;
            bool options = false;
            while (!(t = lines_.token()).empty()) {
                if (t[0] == '-') options = true;
                last = t;
            }
            if (last.empty()) fail(std::string(kw) + ": missing file name");
            if (kw == "map_Kd") {
                m->has_texture_options = options;
                m->texture_line = lines_.line();
            }
        } else {
            if (unknown_.size() < 8) unknown_.insert(std::string(kw));
        }
    }

    LineScanner lines_;
    const std::string& source_;
    MtlScan out_;
    std::set<std::string> unknown_;
    MtlFacts orphan_;
    int orphan_line_ = 0;
};

}  // namespace

MtlScan scan_mtl(std::string_view text, const std::string& source) {
    reject_nul_bytes(text, source);
    return Scanner(text, source).run();
}

}  // namespace luz
