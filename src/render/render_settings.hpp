#pragma once
// What a frame is drawn at: its size and how edges are smoothed. Plain data
// of the 2D layer (the work budget and label placement read it), taken by
// the GL renderer (renderer.hpp).

namespace cgem::render {

// How edges are smoothed: several samples per pixel (MSAA), or one sample
// and a post pass (FXAA, fxaa.hpp).
enum class AntiAliasing { Multisample, Fxaa };

struct RenderSettings {
    int width = 1280;
    int height = 720;
    int msaaSamples = 4;  // clamped to what the driver offers; 1 disables MSAA
    AntiAliasing antiAliasing = AntiAliasing::Multisample;  // Fxaa draws one sample (msaaSamples unused)
    // Draw with GL only the part of the frame the scene's shapes can cover
    // and fill the rest with the background (content_rect.hpp): much less
    // clearing, drawing and reading back for the same picture, but for the
    // odd edge pixel whose coverage the moved viewport's rounding tips. Off,
    // every pixel goes through GL (what tests compare against).
    bool cropToContent = true;
};

}  // namespace cgem::render
