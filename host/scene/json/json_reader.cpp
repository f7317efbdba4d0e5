#include "scene/json/json_reader.h"

#include "scene/geometry.h"
#include "scene/lexing.h"
#include "scene/limits.h"
#include "util/error.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_set>
#include <vector>

namespace luz {

namespace {

// 1-based line of a byte offset.
int line_of(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 3,
// column 5: " prefix, on one line.
std::string reason_of(const std::string& what) {
    std::string s = what;
    if (const auto p = s.find("]"); p != std::string::npos) s = s.substr(p + 1);
    if (const auto p = s.find(": "); p != std::string::npos && s.find("parse error") != std::string::npos)
        s = s.substr(p + 2);
    for (char& c : s) {
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    }
    while (!s.empty() && s.front() == ' ') s.erase(s.begin());
    return s;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

std::string list_choices(std::initializer_list<std::string_view> choices) {
    std::string s;
    for (auto c : choices) {
        if (!s.empty()) s += ", ";
        s.append("\"").append(c).append("\"");
    }
    return s;
}

std::string format_number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// Tracks where the parser is, so that a duplicate key can be reported with its JSON pointer.
struct DuplicateKeyGuard {
    struct Frame {
        bool array = false;
        std::size_t index = 0;                 // arrays: index of the next element
        std::string key;                       // objects: the current key
        std::unordered_set<std::string> keys;  // objects: keys seen
    };
    std::vector<Frame> frames;
    const std::string* source;

    std::string pointer() const {
        std::string p;
        for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
            const Frame& f = frames[i];
            p.append("/").append(f.array ? std::to_string(f.index) : pointer_step(f.key));
        }
        return p;
    }
    // A value (scalar, or a finished object/array) was completed inside the top frame.
    void value_done() {
        if (!frames.empty() && frames.back().array) ++frames.back().index;
    }

    bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, Json& parsed) {
        using E = nlohmann::json::parse_event_t;
        switch (event) {
            case E::object_start:
                frames.push_back(Frame{});
                break;
            case E::array_start: {
                Frame f;
                f.array = true;
                frames.push_back(std::move(f));
                break;
            }
            case E::key: {
                Frame& f = frames.back();
                f.key = parsed.get<std::string>();
                if (!f.keys.insert(f.key).second) {
                    std::string where = pointer() + "/" + pointer_step(f.key);
                    throw UserError(*source + ": " + where + ": duplicate key (each key may appear once)");
                }
                break;
            }
            case E::object_end:
            case E::array_end:
                frames.pop_back();
                value_done();
                break;
            case E::value:
                value_done();
                break;
        }
        return true;
    }
};

}  // namespace

std::string pointer_step(std::string_view key) {
    std::string s;
    for (char c : key) {
        if (c == '~')
            s += "~0";
        else if (c == '/')
            s += "~1";
        else
            s += c;
    }
    return s;
}

Json parse_json_text(std::string_view text, const std::string& source) {
    // nlohmann's lexer takes a NUL byte for the end of the input and would accept "{}\0garbage".
    if (const auto nul = text.find('\0'); nul != std::string_view::npos)
        throw UserError(source, line_of(text, nul), "invalid JSON: a NUL byte (is this a binary file?)");
    DuplicateKeyGuard guard{{}, &source};
    try {
        return Json::parse(text.begin(), text.end(), std::ref(guard), /*allow_exceptions=*/true,
                           /*ignore_comments=*/true);
    } catch (const nlohmann::json::parse_error& e) {
        throw UserError(source, line_of(text, e.byte > 0 ? e.byte - 1 : 0), "invalid JSON: " + reason_of(e.what()));
    } catch (const nlohmann::json::exception& e) {
        // Number overflow (out_of_range.406) carries no position: find the literal.
        std::string reason = reason_of(e.what());
        int line = 0;
        if (const auto q = reason.find('\''); q != std::string::npos) {
            const auto q2 = reason.find('\'', q + 1);
            if (q2 != std::string::npos) {
                const auto at = text.find(reason.substr(q + 1, q2 - q - 1));
                if (at != std::string_view::npos) line = line_of(text, at);
            }
        }
        throw UserError(source, line, "invalid JSON: " + reason);
    }
}

std::string JsonNode::where() const { return *source_ + ": " + (pointer_.empty() ? std::string("/") : pointer_); }

void JsonNode::fail(const std::string& message) const { throw UserError(where() + ": " + message); }

JsonNode JsonNode::child(const Json& value, const std::string& step) const {
    return JsonNode(value, *source_, pointer_ + "/" + step);
}

void JsonNode::expect_object() const {
    if (!value_->is_object()) fail(std::string("must be an object {...}, not ") + value_->type_name());
}

void JsonNode::allow_only(std::initializer_list<std::string_view> allowed) const {
    expect_object();
    for (auto it = value_->begin(); it != value_->end(); ++it) {
        const std::string& key = it.key();
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        std::string_view best;
        std::size_t best_d = 3;  // suggest only near misses
        for (auto a : allowed) {
            const std::size_t d = edit_distance(key, a);
            if (d < best_d) {
                best_d = d;
                best = a;
            }
        }
        std::string msg = "unknown key " + quote_token(key);
        if (!best.empty())
            msg += " (did you mean \"" + std::string(best) + "\"?)";
        else
            msg += " (allowed here: " + list_choices(allowed) + ")";
        child(it.value(), pointer_step(key)).fail(msg);
    }
}

bool JsonNode::has(std::string_view key) const { return value_->is_object() && value_->contains(key); }

JsonNode JsonNode::at(std::string_view key) const {
    expect_object();
    const auto it = value_->find(key);
    if (it == value_->end()) fail("missing required key \"" + std::string(key) + "\"");
    return child(*it, pointer_step(key));
}

std::optional<JsonNode> JsonNode::find(std::string_view key) const {
    expect_object();
    const auto it = value_->find(key);
    if (it == value_->end()) return std::nullopt;
    return child(*it, pointer_step(key));
}

std::size_t JsonNode::array_size(std::size_t min, std::size_t max) const {
    if (!value_->is_array()) fail(std::string("must be an array [...], not ") + value_->type_name());
    const std::size_t n = value_->size();
    if (n < min || n > max) {
        if (min == max) fail("must have " + std::to_string(min) + " elements, not " + std::to_string(n));
        if (n < min) fail("must have at least " + std::to_string(min) + " elements, not " + std::to_string(n));
        fail("must have at most " + std::to_string(max) + " elements, not " + std::to_string(n));
    }
    return n;
}

JsonNode JsonNode::element(std::size_t i) const { return child((*value_)[i], std::to_string(i)); }

double JsonNode::number(Magnitude magnitude) const {
    if (!value_->is_number()) fail(std::string("must be a number, not ") + value_->type_name());
    const double v = value_->get<double>();
    if (!std::isfinite(v)) fail("must be finite");
    if (magnitude == Magnitude::Float && !limits::within_float_range(v))
        fail(format_number(v) + " " + limits::kBeyondFloatRange);
    return v;
}

double JsonNode::number_at_least(double lo, bool inclusive) const {
    const double v = number();
    if (inclusive ? !(v >= lo) : !(v > lo)) {
        fail(std::string("must be ") + (inclusive ? ">= " : "> ") + format_number(lo) + " (got " + format_number(v) +
             ")");
    }
    return v;
}

double JsonNode::number_in(double lo, double hi) const {
    const double v = number();
    if (!(v >= lo && v <= hi)) {
        fail("must be in [" + format_number(lo) + ", " + format_number(hi) + "] (got " + format_number(v) + ")");
    }
    return v;
}

double JsonNode::number_open(double lo, double hi) const {
    const double v = number();
    if (!(v > lo && v < hi)) {
        fail("must be in (" + format_number(lo) + ", " + format_number(hi) + ") (got " + format_number(v) + ")");
    }
    return v;
}

int JsonNode::integer_in(long long lo, long long hi) const {
    const double v = number();
    if (v != std::floor(v)) fail("must be an integer (got " + format_number(v) + ")");
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi))) {
        fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi) + " (got " + format_number(v) + ")");
    }
    return static_cast<int>(v);
}

bool JsonNode::boolean() const {
    if (!value_->is_boolean()) fail(std::string("must be true or false, not ") + value_->type_name());
    return value_->get<bool>();
}

std::string JsonNode::string() const {
    if (!value_->is_string()) fail(std::string("must be a string, not ") + value_->type_name());
    return value_->get<std::string>();
}

std::string JsonNode::choice(std::initializer_list<std::string_view> choices) const {
    const std::string s = string();
    if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
        fail(quote_token(s) + " is not one of " + list_choices(choices));
    }
    return s;
}

dvec3 JsonNode::vec3() const {
    array_size(3, 3);
    return {element(0).number(), element(1).number(), element(2).number()};
}

dvec3 JsonNode::direction() const {
    array_size(3, 3);
    dvec3 v(element(0).number(Magnitude::Any), element(1).number(Magnitude::Any), element(2).number(Magnitude::Any));
    if (!normalize_safely(v)) fail("must be a non-zero vector");
    return v;
}

dvec2 JsonNode::vec2() const {
    array_size(2, 2);
    return {element(0).number(), element(1).number()};
}

Color JsonNode::colour() const {
    if (value_->is_number()) return Color(number_at_least(0.0, true));
    if (!value_->is_array()) fail(std::string("must be a colour: [r, g, b] or one number, not ") + value_->type_name());
    array_size(3, 3);
    return {element(0).number_at_least(0.0, true), element(1).number_at_least(0.0, true),
            element(2).number_at_least(0.0, true)};
}

}  // namespace luz
