#include "scene/palette.hpp"

namespace cgem::scene {

const std::map<std::string, Color>& palette() {
    static const std::map<std::string, Color> p = {
        {"red", {0.86f, 0.13f, 0.13f}},    {"blue", {0.13f, 0.37f, 0.85f}},    {"green", {0.12f, 0.62f, 0.30f}},
        {"orange", {0.95f, 0.55f, 0.10f}}, {"purple", {0.52f, 0.28f, 0.76f}},  {"teal", {0.05f, 0.60f, 0.62f}},
        {"gold", {0.85f, 0.68f, 0.10f}},   {"gray", {0.55f, 0.55f, 0.57f}},    {"black", {0.08f, 0.08f, 0.09f}},
        {"white", {1.0f, 1.0f, 1.0f}},     {"magenta", {0.80f, 0.18f, 0.60f}}, {"brown", {0.55f, 0.35f, 0.18f}},
        {"olive", {0.48f, 0.55f, 0.12f}},  {"navy", {0.12f, 0.23f, 0.48f}},
    };
    return p;
}

Color inkFor(const Color& bg) {
    const float luminance = 0.2126f * bg.r + 0.7152f * bg.g + 0.0722f * bg.b;
    return luminance > 0.5f ? Color{0.08f, 0.08f, 0.09f} : Color{0.93f, 0.93f, 0.94f};
}

}  // namespace cgem::scene
