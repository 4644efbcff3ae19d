// x3d2ogre speed: converting JinLOA4.x3d and HAnim1SpecificationLOA3Animation.x3d
// (skeleton, clips, mesh, materials, through the stylesheets and the output checks), against a
// libxml2 baseline measured in the same run on the same bytes: parsing the input and serialising
// documents holding exactly the converter's output. Target: conversion <= 3x the baseline.
#include "converters/x3d2ogre/conversion.h"
#include "core/atomic_file.h"

#include <benchmark/benchmark.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <string>
#include <vector>

namespace {

std::string corpus(const char* name) { return std::string(HANIM_SHARED_DIR) + "/corpus/x3d/" + name; }

void BM_Convert(benchmark::State& state, const char* file) {
  const std::string path = corpus(file);
  size_t outBytes = 0;
  for (auto _ : state) {
    hanim::Diagnostics d;
    hanim::x3d::Conversion c = hanim::x3d::convertX3d(path, {}, d);
    outBytes = c.skeletonXml.size() + c.meshXml.size() + c.materialScript.size();
    benchmark::DoNotOptimize(c.skeletonXml.data());
  }
  state.counters["output_bytes"] = double(outBytes);
}

void BM_Libxml2Baseline(benchmark::State& state, const char* file) {
  const std::string path = corpus(file);
  hanim::Diagnostics d;
  const hanim::x3d::Conversion c = hanim::x3d::convertX3d(path, {}, d);
  const std::string input = hanim::readFile(path);
  // The output documents, parsed once; the loop serialises them (the same number of bytes).
  std::vector<xmlDocPtr> outputs;
  for (const std::string* s : {&c.skeletonXml, &c.meshXml})
    if (!s->empty()) outputs.push_back(xmlReadMemory(s->data(), int(s->size()), "out.xml", nullptr, XML_PARSE_NONET));
  for (auto _ : state) {
    xmlDocPtr in = xmlReadMemory(input.data(), int(input.size()), path.c_str(), nullptr, XML_PARSE_NONET);
    benchmark::DoNotOptimize(in);
    xmlFreeDoc(in);
    for (xmlDocPtr o : outputs) {
      xmlChar* buf = nullptr;
      int len = 0;
      xmlDocDumpMemory(o, &buf, &len);
      benchmark::DoNotOptimize(buf);
      xmlFree(buf);
    }
  }
  for (xmlDocPtr o : outputs) xmlFreeDoc(o);
  state.counters["input_bytes"] = double(input.size());
}

BENCHMARK_CAPTURE(BM_Convert, JinLOA4, "JinLOA4.x3d")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Libxml2Baseline, JinLOA4, "JinLOA4.x3d")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Convert, HAnim1LOA3, "HAnim1SpecificationLOA3Animation.x3d")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Libxml2Baseline, HAnim1LOA3, "HAnim1SpecificationLOA3Animation.x3d")
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
