// Typed, path-aware access to a parsed JSON scene: every value read through a JsonNode is
// checked (type, range, finiteness), and every failure names the file and the JSON pointer of
// the field: "scene.json: /objects/3/radius: must be > 0 (got -1)".
#pragma once

#include "scene/lexing.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace luz {

using Json = nlohmann::ordered_json;  // keeps the file's key order (materials are numbered by it)

// Parses the text, refusing duplicate keys (nlohmann would keep the last silently); comments
// (// and /* */) are allowed. Syntax errors name the line: "scene.json:12: ...".
Json parse_json_text(std::string_view text, const std::string& source);

class JsonNode {
public:
    JsonNode(const Json& value, const std::string& source, std::string pointer = "")
        : value_(&value), source_(&source), pointer_(std::move(pointer)) {}

    const Json& raw() const { return *value_; }
    const std::string& pointer() const { return pointer_; }
    const std::string& source() const { return *source_; }
    // "scene.json: /objects/3" (for messages about the node as a whole)
    std::string where() const;
    [[noreturn]] void fail(const std::string& message) const;

    // Objects
    bool is_object() const { return value_->is_object(); }
    void expect_object() const;
    // Fails on any key not in `allowed`, suggesting the nearest allowed one.
    void allow_only(std::initializer_list<std::string_view> allowed) const;
    bool has(std::string_view key) const;
    JsonNode at(std::string_view key) const;                   // required key
    std::optional<JsonNode> find(std::string_view key) const;  // optional key

    // Arrays
    bool is_array() const { return value_->is_array(); }
    std::size_t array_size(std::size_t min, std::size_t max) const;  // fails outside [min, max]
    JsonNode element(std::size_t i) const;

    // Scalars
    double number(Magnitude magnitude = Magnitude::Float) const;  // finite (lexing.h: Magnitude)
    double number_at_least(double lo, bool inclusive) const;
    double number_in(double lo, double hi) const;    // closed interval
    double number_open(double lo, double hi) const;  // open interval
    int integer_in(long long lo, long long hi) const;
    bool boolean() const;
    std::string string() const;
    // One of `choices`; fails listing them.
    std::string choice(std::initializer_list<std::string_view> choices) const;

    // Composites
    dvec3 vec3() const;       // [x, y, z]
    dvec3 direction() const;  // [x, y, z], non-zero, returned normalised
    dvec2 vec2() const;       // [u, v]
    Color colour() const;     // [r, g, b] or one number for grey; every channel >= 0

private:
    JsonNode child(const Json& value, const std::string& step) const;

    const Json* value_;
    const std::string* source_;
    std::string pointer_;
};

// The JSON pointer escape of one key (RFC 6901: ~ -> ~0, / -> ~1).
std::string pointer_step(std::string_view key);

}  // namespace luz
