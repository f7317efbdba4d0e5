#include "kernel_reachability.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace luz::test {

namespace {

std::string shell_quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Identifiers, numbers and one- or two-character punctuators; string and character literals
// are kept whole (so that their contents are never taken for calls).
std::vector<std::string> tokens(const std::string& text) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (std::isspace(c)) {
            ++i;
        } else if (std::isalpha(c) || c == '_') {
            std::size_t j = i;
            while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
            out.push_back(text.substr(i, j - i));
            i = j;
        } else if (std::isdigit(c) ||
                   (c == '.' && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
            std::size_t j = i;
            while (j < text.size() &&
                   (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '.' ||
                    ((text[j] == '+' || text[j] == '-') && (text[j - 1] == 'e' || text[j - 1] == 'E'))))
                ++j;
            out.push_back(text.substr(i, j - i));
            i = j;
        } else if (c == '"' || c == '\'') {
            std::size_t j = i + 1;
            while (j < text.size() && text[j] != static_cast<char>(c)) j += text[j] == '\\' ? 2 : 1;
            out.push_back(text.substr(i, j + 1 - i));
            i = j + 1;
        } else {
            const std::string two = text.substr(i, 2);
            const bool pair = two == "&&" || two == "||" || two == "==" || two == "!=" || two == "<=" || two == ">=" ||
                              two == "->" || two == "++" || two == "--" || two == "<<" || two == ">>";
            out.push_back(pair ? two : text.substr(i, 1));
            i += pair ? 2 : 1;
        }
    }
    return out;
}

bool is_identifier(const std::string& token) {
    return std::isalpha(static_cast<unsigned char>(token[0])) || token[0] == '_';
}

// The index just past the bracket that closes the one at `open` (`(` or `{`).
std::size_t past_closing(const std::vector<std::string>& t, std::size_t open) {
    const std::string o = t[open], c = o == "(" ? ")" : "}";
    int depth = 0;
    for (std::size_t i = open; i < t.size(); ++i) {
        if (t[i] == o) ++depth;
        if (t[i] == c && --depth == 0) return i + 1;
    }
    return t.size();
}

// One statement from `i`: a block, or everything to its `;` (an `if` with its `else`).
std::size_t past_statement(const std::vector<std::string>& t, std::size_t i) {
    if (i >= t.size()) return i;
    if (t[i] == "{") return past_closing(t, i);
    if (t[i] == "if" && i + 1 < t.size() && t[i + 1] == "(") {
        std::size_t j = past_statement(t, past_closing(t, i + 1));
        if (j < t.size() && t[j] == "else") j = past_statement(t, j + 1);
        return j;
    }
    int depth = 0;
    for (; i < t.size(); ++i) {
        if (t[i] == "(" || t[i] == "{") ++depth;
        if (t[i] == ")" || t[i] == "}") --depth;
        if (t[i] == ";" && depth == 0) return i + 1;
    }
    return i;
}

// A condition's value where it is a constant: 0, 1, or -1 (not a constant). Integer literals,
// !, &&, || and parentheses; anything else is unknown, and `0 && unknown` is 0.
class Condition {
public:
    Condition(const std::vector<std::string>& t, std::size_t begin, std::size_t end) : t_(t), i_(begin), end_(end) {}
    int value() {
        const int v = disjunction();
        return i_ == end_ ? v : -1;
    }

private:
    const std::vector<std::string>& t_;
    std::size_t i_, end_;

    int disjunction() {
        int v = conjunction();
        while (i_ < end_ && t_[i_] == "||") {
            ++i_;
            const int w = conjunction();
            v = (v == 1 || w == 1) ? 1 : (v == 0 && w == 0) ? 0 : -1;
        }
        return v;
    }
    int conjunction() {
        int v = unary();
        while (i_ < end_ && t_[i_] == "&&") {
            ++i_;
            const int w = unary();
            v = (v == 0 || w == 0) ? 0 : (v == 1 && w == 1) ? 1 : -1;
        }
        return v;
    }
    int unary() {
        if (i_ < end_ && t_[i_] == "!") {
            ++i_;
            const int v = unary();
            return v < 0 ? -1 : 1 - v;
        }
        if (i_ < end_ && t_[i_] == "(") {
            const std::size_t close = past_closing(t_, i_) - 1;
            Condition inner(t_, i_ + 1, close);
            const int v = inner.value();
            i_ = close + 1;
            if (i_ < end_ && t_[i_] != "&&" && t_[i_] != "||") return unknown_operand();
            return v;
        }
        if (i_ < end_ && std::isdigit(static_cast<unsigned char>(t_[i_][0])) &&
            (i_ + 1 == end_ || t_[i_ + 1] == "&&" || t_[i_ + 1] == "||"))
            return std::strtol(t_[i_++].c_str(), nullptr, 0) != 0 ? 1 : 0;
        return unknown_operand();
    }
    // Skips an operand that is not a constant, up to the next && or || outside brackets.
    int unknown_operand() {
        while (i_ < end_ && t_[i_] != "&&" && t_[i_] != "||")
            i_ = (t_[i_] == "(" || t_[i_] == "{") ? past_closing(t_, i_) : i_ + 1;
        return -1;
    }
};

// The names a body calls, not counting the branches a false (or true) constant condition rules
// out.
void collect_calls(const std::vector<std::string>& t, std::size_t begin, std::size_t end,
                   std::set<std::string>& calls) {
    for (std::size_t i = begin; i < end;) {
        if (t[i] == "if" && i + 1 < end && t[i + 1] == "(") {
            const std::size_t cond_end = past_closing(t, i + 1);
            const int v = Condition(t, i + 2, cond_end - 1).value();
            collect_calls(t, i + 2, cond_end - 1, calls);
            const std::size_t then_end = past_statement(t, cond_end);
            std::size_t else_end = then_end;
            if (then_end < end && t[then_end] == "else") else_end = past_statement(t, then_end + 1);
            if (v != 0) collect_calls(t, cond_end, then_end, calls);
            if (v != 1 && else_end > then_end) collect_calls(t, then_end + 1, else_end, calls);
            i = else_end;
            continue;
        }
        if (is_identifier(t[i]) && i + 1 < end && t[i + 1] == "(") calls.insert(t[i]);
        ++i;
    }
}

}  // namespace

std::string preprocess_kernel(const std::string& source, const std::string& options, const std::string& scratch_dir) {
    const std::string in = scratch_dir + "/kernel.cl", out = scratch_dir + "/kernel.i";
    std::ofstream(in, std::ios::binary) << source;
    std::vector<std::string> words = {LUZ_PREPROCESSOR, "-E", "-P", "-x", "c", "-D__OPENCL_VERSION__=120"};
    std::istringstream split(options);
    for (std::string w; split >> w;)
        if (w.rfind("-D", 0) == 0) words.push_back(w);
    words.insert(words.end(), {in, "-o", out});
    std::string command;
    for (const std::string& w : words) command.append(shell_quoted(w)).append(" ");
    command.append("2> ").append(shell_quoted(out + ".log"));
    if (std::system(command.c_str()) != 0) {
        std::ifstream log(out + ".log");
        std::stringstream s;
        s << log.rdbuf();
        throw std::runtime_error("the preprocessor failed: " + command + "\n" + s.str());
    }
    std::ifstream result(out, std::ios::binary);
    std::stringstream s;
    s << result.rdbuf();
    return s.str();
}

std::set<std::string> reachable_functions(const std::string& preprocessed, const std::string& entry) {
    const std::vector<std::string> t = tokens(preprocessed);
    // Function definitions at file scope: NAME ( ... ) { body }.
    std::map<std::string, std::set<std::string>> calls;
    for (std::size_t i = 0; i < t.size();) {
        if (t[i] == "{") {  // a struct or an initialiser at file scope
            i = past_closing(t, i);
            continue;
        }
        if (i + 1 < t.size() && t[i + 1] == "(" && is_identifier(t[i])) {
            const std::size_t params_end = past_closing(t, i + 1);
            if (params_end < t.size() && t[params_end] == "{") {
                const std::size_t body_end = past_closing(t, params_end);
                collect_calls(t, params_end + 1, body_end - 1, calls[t[i]]);
                i = body_end;
                continue;
            }
            i = params_end;
            continue;
        }
        ++i;
    }
    std::set<std::string> reached;
    std::vector<std::string> todo = {entry};
    while (!todo.empty()) {
        const std::string f = todo.back();
        todo.pop_back();
        if (!calls.count(f) || !reached.insert(f).second) continue;
        for (const std::string& g : calls[f]) todo.push_back(g);
    }
    return reached;
}

}  // namespace luz::test
