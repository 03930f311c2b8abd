#include "render/frame_texts.hpp"

namespace cgem::render {

FrameText::FrameText(const std::string& markup, double sizePx, int haloPx)
    : markup_(&markup), runs_(text::parseMarkup(markup)), sizePx_(sizePx), haloPx_(haloPx) {}

const text::TextBitmap& FrameText::bitmap(const text::Typesetter& typesetter) const {
    if (!set_) set_ = std::make_unique<text::TextBitmap>(typesetter.layout(runs_, sizePx_, haloPx_));
    return *set_;
}

FrameTexts::FrameTexts(const DrawList& frame, int height) {
    const double scale = height / 720.0;
    labels_.reserve(frame.labels.size());
    for (const LabelPrim& l : frame.labels) labels_.emplace_back(l.markup, l.sizePx * scale, labelHaloPx(height));
    texts_.reserve(frame.texts.size());
    for (const ScreenText& t : frame.texts) texts_.emplace_back(t.markup, t.sizePx * scale, textHaloPx(height));
    matrices_.reserve(frame.matrices.size());
    matrixTexts_.reserve(frame.matrices.size());
    for (const ScreenMatrix& m : frame.matrices) {
        matrices_.push_back(layoutMatrix(m));
        std::vector<FrameText>& texts = matrixTexts_.emplace_back();
        texts.reserve(matrices_.back().texts.size());
        for (const ScreenText& t : matrices_.back().texts)
            texts.emplace_back(t.markup, t.sizePx * scale, textHaloPx(height));
    }
}

}  // namespace cgem::render
