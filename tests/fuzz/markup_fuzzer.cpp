// libFuzzer target: any bytes as label text, through the ${...} template
// parser and number formatting, the markup parser, the work budget's size
// bound and the typesetter (set at a small size, so each input stays cheap).
// A malformed field or text that is not UTF-8 may only be an InputError. Built by scripts/fuzz.sh.
#include "core/error.hpp"
#include "scene/text_template.hpp"
#include "text/markup.hpp"
#include "text/typesetter.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const cgem::text::Typesetter typesetter(cgem::text::Typesetter::defaultFonts());
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        for (const cgem::scene::TemplateField& f : cgem::scene::parseTemplate(text)) {
            double v = 0;
            std::memcpy(&v, data + f.begin, std::min(sizeof v, size - f.begin));  // any double, NaN and inf included
            cgem::scene::formatNumber(v, f, 3);
        }
    } catch (const cgem::InputError&) {
        // A malformed field, reported as such.
    }
    std::vector<cgem::text::Run> runs;
    try {
        runs = cgem::text::parseMarkup(text);
    } catch (const cgem::InputError&) {
        return 0;  // not UTF-8: the reader reports it, with its position (tests/fuzz/markup-corpus/)
    }
    const cgem::text::Typesetter::Extent bound = typesetter.bound(runs, 9.0, 1);
    const cgem::text::TextBitmap bitmap = typesetter.layout(runs, 9.0, 1);
    // The budget's bound must hold for whatever the text is.
    if (bitmap.width > bound.width || bitmap.height > bound.height) __builtin_trap();
    return 0;
}
