#pragma once
// UTF-8 well-formedness, for text that goes where only UTF-8 may (JSON, HTML).
#include <cstddef>
#include <string>

namespace cgem {

// The length of the well-formed UTF-8 sequence at text[i] (1..4), or 0 when
// the bytes there are not one (a stray continuation byte, an overlong form,
// a surrogate, past U+10FFFF, or cut short).
std::size_t utf8SequenceAt(const std::string& text, std::size_t i);

// Whether the whole text is well-formed UTF-8.
bool isValidUtf8(const std::string& text);

}  // namespace cgem
