#include "core/error.hpp"

namespace cgem {

std::string SourceLoc::str() const {
    if (!known()) return file;
    // Appended piecewise: GCC 12 misreports operator+ chains here (-Wrestrict).
    std::string s = file;
    s.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
    return s;
}

}  // namespace cgem
