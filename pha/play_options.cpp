#include "pha/play_options.h"

#include "pha/weight_function.h"

namespace hanim::pha {

void addProgramOptions(hanim::cli::OptionTable& t, ProgramChoice& c) {
  t.group("program");
  t.value("--root", "DIR", "the animation root ROOT (default: rootDir of pha.config.xml, else the program's folder)",
          [&c](const std::string& v) { c.root = v; });
  t.value("--config", "FILE", "configuration (default: the nearest pha.config.xml beside the program or above it)",
          [&c](const std::string& v) { c.config = v; });
  t.value("--procedure", "NAME", "the entry procedure of the program's module (default: main)",
          [&c](const std::string& v) {
            if (v.empty()) throw hanim::cli::UsageError("--procedure needs a name");
            c.procedure = v;
          });
  t.value(
      "--arg", "NAME=VALUE", "a value for a param of the entry procedure (R10.2; repeatable)",
      [&c](const std::string& v) {
        const size_t eq = v.find('=');
        if (eq == std::string::npos || eq == 0)
          throw hanim::cli::UsageError("--arg takes NAME=VALUE (e.g. --arg steps=6), not '" + v + "'");
        const std::string name = v.substr(0, eq);
        for (const auto& [known, value] : c.arguments)
          if (known == name) throw hanim::cli::UsageError("--arg " + name + " is given twice");
        c.arguments.emplace_back(name, v.substr(eq + 1));
      },
      true);
  t.value("--mode", "1|2|3", "blend mode (R7.4; default: the configuration's transition, else 2)",
          [&c](const std::string& v) {
            if (v != "1" && v != "2" && v != "3")
              throw hanim::cli::UsageError("--mode must be 1, 2 or 3 (R7.4), not '" + v + "'");
            c.mode = v[0] - '0';
          });
  t.value("--max-clips", "N", "most clip instances the program may expand to (default 1000000)",
          [&c](const std::string& v) {
            c.limits.maxClipInstances =
                uint64_t(hanim::cli::parseInteger("--max-clips", v, 1, 999'999'999'999'999'999LL));
          });
  // The expansion keeps its own stack on the heap; 10,000 levels bound its memory.
  t.value("--max-depth", "N", "deepest procedure nesting (default 256, at most 10000)", [&c](const std::string& v) {
    c.limits.maxDepth = uint32_t(hanim::cli::parseInteger("--max-depth", v, 1, 10'000));
  });
}

std::vector<std::pair<std::string, std::string>> entryArguments(const Config& config, const ProgramChoice& choice) {
  std::vector<std::pair<std::string, std::string>> r;
  for (const auto& [name, value] : config.arguments) {
    bool overridden = false;
    for (const auto& [n, v] : choice.arguments) overridden = overridden || n == name;
    if (!overridden) r.emplace_back(name, value);
  }
  r.insert(r.end(), choice.arguments.begin(), choice.arguments.end());
  return r;
}

void addBlendOptions(hanim::cli::OptionTable& t, BlendSettings& s) {
  t.group("blending");
  t.value("--weight", "linear|cosine|circular|cubic", "transition weight function (default cosine, R7.6)",
          [&s](const std::string& v) {
            const auto f = parseWeightFunction(v);
            if (!f) throw hanim::cli::UsageError("--weight must be linear, cosine, circular or cubic, not '" + v + "'");
            s.weight = *f;
          });
  t.flag("--slerp", "spherical rotation interpolation (default NLERP, R7.7)",
         [&s] { s.interpolation.rotation = RotationInterpolation::Slerp; });
  t.flag("--spline", "Catmull-Rom translation between keys (default linear, R7.7)",
         [&s] { s.interpolation.translation = TranslationInterpolation::Spline; });
  t.flag("--pair-only", "transitions pair only bones animated in both clips (R7.2)",
         [&s] { s.transition.pairOnly = true; });
  t.value("--speed-floor", "DEG_PER_S", "floor of the mean speed for automatic lengths (default 30, R7.3)",
          [&s](const std::string& v) {
            const double d = hanim::cli::parseNumber("--speed-floor", v, 1e-6, 1e6);
            s.transition.speedFloor = d * 3.14159265358979323846 / 180.0;
          });
  t.value("--root-motion", "accumulate|absolute", "root translation across clips (default accumulate, §8)",
          [&s](const std::string& v) {
            if (v == "accumulate")
              s.rootMotion = RootMotion::Accumulate;
            else if (v == "absolute")
              s.rootMotion = RootMotion::Absolute;
            else
              throw hanim::cli::UsageError("--root-motion must be accumulate or absolute, not '" + v + "'");
          });
  t.flag("--no-transitions", "join clips with no transitions (R11.2)", [&s] { s.transitions = false; });
}

void addDiagnosticsOption(hanim::cli::OptionTable& t, bool& json, bool formatAlias) {
  t.group("diagnostics");
  hanim::cli::Option o;
  o.name = "--diagnostics";
  if (formatAlias) o.aliases = {"--format"};
  o.value = "text|json";
  o.help = "diagnostics as FILE:LINE:COL lines on stderr (text, default) or JSON on stdout";
  o.apply = [&json](const std::string& v) {
    if (v != "text" && v != "json") throw hanim::cli::UsageError("--diagnostics must be text or json, not '" + v + "'");
    json = v == "json";
  };
  t.add(std::move(o));
}

void addModelOption(hanim::cli::OptionTable& t, std::vector<std::string>& models, bool repeatable) {
  t.group("model");
  t.value(
      "--model", "FILE",
      std::string("the humanoid: OGRE .mesh.xml/.mesh or .skeleton.xml/.skeleton, or an X3D H-Anim file") +
          (repeatable ? " (repeat for several)" : ""),
      [&models](const std::string& v) { models.push_back(v); }, repeatable);
}

}  // namespace hanim::pha
