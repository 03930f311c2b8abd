#include "scene/captions.hpp"

#include "scene/evaluate.hpp"
#include "scene/text_template.hpp"

namespace cgem::scene {

Captions timedCaptions(const Scene& scene, const WarningSink& warn) {
    Captions out;
    for (const Caption& c : scene.captions) {
        const Environment env = evaluateValues(scene, c.startSec, warn);
        std::vector<Value> values;
        for (const Expr& f : c.text.fields) values.push_back(evaluateExpr(f, env, c.startSec, warn));
        out.push_back({c.startSec, c.endSec, fillTemplate(c.text.markup, values, 3)});
    }
    return out;
}

}  // namespace cgem::scene
