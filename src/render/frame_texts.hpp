#pragma once
// A frame's texts, laid out once. Every label, screen text and matrix text of
// a frame, its markup parsed, at this frame's pixel size and halo, and the
// matrices' layouts; each typeset on first use and kept, so label placement,
// the work budget, the overlay and the layout boxes read one bitmap rather
// than each parsing and typesetting again. Placement moves labels (placedPx),
// which changes where a bitmap goes, never the bitmap: the frame's texts
// serve it before placement and after.
#include "core/draw_list.hpp"
#include "render/overlay.hpp"
#include "text/markup.hpp"
#include "text/typesetter.hpp"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace cgem::render {

// One text as this frame sets it.
class FrameText {
public:
    // Parses the markup: InputError for bad markup.
    FrameText(const std::string& markup, double sizePx, int haloPx);

    const std::string& markup() const { return *markup_; }
    const std::vector<text::Run>& runs() const { return runs_; }
    double sizePx() const { return sizePx_; }  // em size in this frame's pixels
    int haloPx() const { return haloPx_; }  // the halo, and the bitmap's margin

    // Set with its halo as its margin (TextBitmap::halo) on the first call;
    // the same bitmap after. RuntimeError when the fonts fail.
    const text::TextBitmap& bitmap(const text::Typesetter& typesetter) const;

private:
    const std::string* markup_;  // the frame's (or its matrix layout's)
    std::vector<text::Run> runs_;
    double sizePx_;
    int haloPx_;
    mutable std::unique_ptr<text::TextBitmap> set_;
};

class FrameTexts {
public:
    // Parses the markup of every text (InputError for bad markup) and lays
    // out the matrices for a frame `height` rows tall. Typesets nothing:
    // what a work budget must bound comes first.
    FrameTexts(const DrawList& frame, int height);

    const FrameText& label(std::size_t i) const { return labels_[i]; }
    const FrameText& text(std::size_t i) const { return texts_[i]; }
    std::size_t matrixCount() const { return matrices_.size(); }
    const MatrixLayout& matrix(std::size_t m) const { return matrices_[m]; }
    // The text of matrix(m).texts[k].
    const FrameText& matrixText(std::size_t m, std::size_t k) const { return matrixTexts_[m][k]; }

private:
    std::vector<FrameText> labels_, texts_;
    std::vector<MatrixLayout> matrices_;
    std::vector<std::vector<FrameText>> matrixTexts_;
};

}  // namespace cgem::render
