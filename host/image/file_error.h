// What the image file writers and readers throw: the trouble without the file's name, which the
// caller adds (it knows the name the user gave; the writers see a temporary file).
#pragma once

#include <stdexcept>
#include <string>

namespace luz {

class ImageFileError : public std::runtime_error {
public:
    explicit ImageFileError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace luz
