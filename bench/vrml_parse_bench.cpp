// ClassicVRML parsing speed: a generated humanoid scene of about 1 MB, written in ClassicVRML and in
// the XML encoding (the same nodes and numbers), parsed into the X3D tree by the VRML reader
// (converters/x3d/vrml_reader.h) and, in the same run, by libxml2 (xmlReadMemory, and the suite's
// XmlDocument::parseMemory which adds line/column bookkeeping); then each loaded as a whole scene.
// Target: the VRML reader takes no longer than libxml2 on the equivalent XML.
#include "converters/x3d/scene.h"
#include "converters/x3d/vrml_reader.h"

#include <benchmark/benchmark.h>
#include <libxml/parser.h>

#include <cstdio>
#include <string>

namespace {

struct Texts {
  std::string vrml, xml;
};

/// 420 joints in chains of 6 under the root, each with a segment holding a 60-point
/// IndexedFaceSet, and a TimeSensor with one OrientationInterpolator (21 keys) per joint, ROUTEd.
const Texts& texts() {
  static const Texts t = [] {
    Texts r;
    char buf[128];
    auto num = [&](double v) {
      std::snprintf(buf, sizeof buf, "%.6g", v);
      return std::string(buf);
    };
    std::string v =
        "#X3D V4.0 utf8\nPROFILE Immersive\nCOMPONENT HAnim:1\n"
        "DEF hanim_fig HAnimHumanoid { name \"fig\" version \"2.0\"\n"
        " skeleton DEF hanim_humanoid_root HAnimJoint { name \"humanoid_root\" center 0 1 0 children [\n";
    std::string x =
        "<?xml version='1.0' encoding='UTF-8'?>\n<X3D profile='Immersive' version='4.0'><head><component "
        "name='HAnim' level='1'/></head><Scene>\n<HAnimHumanoid DEF='hanim_fig' name='fig' version='2.0'>\n"
        "<HAnimJoint DEF='hanim_humanoid_root' containerField='skeleton' name='humanoid_root' "
        "center='0 1 0'>\n";
    const int chains = 70, depth = 6;
    std::string routesV, routesX, interpV, interpX;
    for (int c = 0; c < chains; ++c) {
      std::string closeV, closeX;
      for (int d = 0; d < depth; ++d) {
        const std::string id = "j" + std::to_string(c) + "_" + std::to_string(d);
        const std::string center = num(0.01 * c) + " " + num(1 - 0.1 * d) + " " + num(0.001 * d);
        std::string points;
        std::string index;
        for (int p = 0; p < 60; ++p) {
          points += (p ? ", " : "") + num(0.01 * c + 0.001 * p) + " " + num(1 - 0.1 * d - 0.0005 * p) + " " +
                    num(0.002 * (p % 7));
          if (p >= 2) index += std::to_string(p - 2) + " " + std::to_string(p - 1) + " " + std::to_string(p) + " -1 ";
        }
        std::string pointsX = points;
        for (char& ch : pointsX)
          if (ch == ',') ch = ' ';
        v += "DEF " + id + " HAnimJoint { name \"" + id + "\" center " + center + " children [\n" + "  DEF s" + id +
             " HAnimSegment { name \"s" + id + "\" children Shape { geometry IndexedFaceSet {\n" + "    coordIndex [ " +
             index + "]\n    coord Coordinate { point [ " + points + " ] } } } }\n";
        x += "<HAnimJoint DEF='" + id + "' name='" + id + "' center='" + center + "'>\n" + "  <HAnimSegment DEF='s" +
             id + "' name='s" + id + "'><Shape><IndexedFaceSet coordIndex='" + index + "'>\n    <Coordinate point='" +
             pointsX + "'/></IndexedFaceSet></Shape></HAnimSegment>\n";
        closeV += "] }\n";
        closeX += "</HAnimJoint>\n";
        std::string keys, values;
        for (int k = 0; k <= 20; ++k) {
          keys += num(k / 20.0) + " ";
          values += std::string(k ? ", " : "") + "1 0 0 " + num(0.05 * k);
        }
        std::string valuesX = values;
        for (char& ch : valuesX)
          if (ch == ',') ch = ' ';
        interpV += "DEF o" + id + " OrientationInterpolator { key [ " + keys + "] keyValue [ " + values + " ] }\n";
        interpX += "<OrientationInterpolator DEF='o" + id + "' key='" + keys + "' keyValue='" + valuesX + "'/>\n";
        routesV += "ROUTE T.fraction_changed TO o" + id + ".set_fraction\nROUTE o" + id + ".value_changed TO " + id +
                   ".set_rotation\n";
        routesX += "<ROUTE fromNode='T' fromField='fraction_changed' toNode='o" + id +
                   "' toField='set_fraction'/>\n<ROUTE fromNode='o" + id + "' fromField='value_changed' toNode='" + id +
                   "' toField='set_rotation'/>\n";
      }
      v += closeV;
      x += closeX;
    }
    v += "] } }\nDEF T TimeSensor { cycleInterval 2 loop TRUE }\n" + interpV + routesV;
    x += "</HAnimJoint></HAnimHumanoid>\n<TimeSensor DEF='T' cycleInterval='2' loop='true'/>\n" + interpX + routesX +
         "</Scene></X3D>\n";
    r.vrml = std::move(v);
    r.xml = std::move(x);
    return r;
  }();
  return t;
}

void BM_VrmlReader(benchmark::State& state) {
  const std::string& t = texts().vrml;
  for (auto _ : state) {
    // The reader keeps the text (for places and --fix): the copy it takes is timed with it.
    hanim::XmlDocument d = hanim::x3d::readVrml(t, "bench.x3dv");
    benchmark::DoNotOptimize(d.root());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(t.size()));
  state.counters["bytes"] = double(t.size());
}

void BM_Libxml2ReadMemory(benchmark::State& state) {
  const std::string& t = texts().xml;
  for (auto _ : state) {
    xmlDocPtr d = xmlReadMemory(t.data(), int(t.size()), "bench.x3d", nullptr, XML_PARSE_NONET);
    benchmark::DoNotOptimize(d);
    xmlFreeDoc(d);
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(t.size()));
  state.counters["bytes"] = double(t.size());
}

void BM_XmlDocumentParse(benchmark::State& state) {
  const std::string& t = texts().xml;
  for (auto _ : state) {
    hanim::XmlDocument d = hanim::XmlDocument::parseMemory(t, "bench.x3d");
    benchmark::DoNotOptimize(d.root());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(t.size()));
}

void BM_SceneLoad(benchmark::State& state, bool vrml) {
  const std::string& t = vrml ? texts().vrml : texts().xml;
  size_t nodes = 0;
  for (auto _ : state) {
    auto s = hanim::x3d::Scene::loadMemory(t, vrml ? "bench.x3dv" : "bench.x3d");
    nodes = s->allNodes().size();
    benchmark::DoNotOptimize(s.get());
  }
  state.counters["nodes"] = double(nodes);
}

}  // namespace

BENCHMARK(BM_VrmlReader)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Libxml2ReadMemory)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_XmlDocumentParse)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneLoad, vrml, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneLoad, xml, false)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
