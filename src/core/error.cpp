#include "core/error.hpp"

namespace cgem {

std::string SourceLoc::str() const {
    if (!known()) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace cgem
