// libFuzzer target: any bytes as a scene file, through the reader, the value
// graph check, the label markup and ${...} templates, the evaluator, the
// renderer's work budget and label placement with its ⊙/⊗ marks (no GL: both
// are arithmetic), the captions and the canonical form cgem build keys on. A bad scene may
// only ever be an InputError; anything else (a crash, a sanitizer report,
// another exception) is a bug. Built by scripts/fuzz.sh.
#include "core/diagnostics.hpp"
#include "render/end_on_marks.hpp"
#include "render/label_placement.hpp"
#include "render/render_settings.hpp"
#include "render/work_budget.hpp"
#include "scene/captions.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"
#include "scene/render_identity.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const cgem::WarningSink ignore = [](const std::string&) {};
    try {
        const cgem::scene::Scene scene = cgem::scene::loadSceneString(text, "fuzz.yaml", ignore);
        // A few frames between the ends the loader already evaluated.
        const double end = scene.settings.durationSec;
        static const cgem::text::Typesetter typesetter(cgem::text::Typesetter::defaultFonts());
        const cgem::render::RenderSettings small{320, 180, 1};
        cgem::render::LabelPlacer placer(small.width, small.height, typesetter);
        for (double t : {end * 0.37, end * 0.5}) {
            cgem::DrawList frame = cgem::scene::evaluate(scene, t, ignore);
            cgem::render::checkFrameBudget(frame, small, &typesetter);  // what the renderer refuses is never placed
            placer.place(frame, true);
            cgem::render::endOnMarks(frame, small.width, small.height);
        }
        // Captions with their values, and what a build keys the scene on.
        for (const cgem::TimedText& c : cgem::scene::timedCaptions(scene, ignore)) (void)c.text.size();
        (void)cgem::scene::renderIdentity(text);
    } catch (const cgem::InputError&) {
        // Bad input, reported as such: the expected outcome for most inputs.
    }
    return 0;
}
