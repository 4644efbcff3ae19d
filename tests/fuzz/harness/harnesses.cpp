#include "tests/fuzz/harness/harness.h"

namespace hanim::fuzz {

const std::vector<Harness>& harnesses() {
  static const std::vector<Harness> all = {
      {"ogre_xml", ogreXml},       {"pha_parser", phaParser},
      {"pha_link", phaLink},       {"pha_expression", phaExpression},
      {"x3d_convert", x3dConvert}, {"validator", validator},
      {"vrml_reader", vrmlReader}, {"gzip_input", gzipInput},
      {"pha_edit", phaEdit},       {"bvh_reader", bvhReader},
  };
  return all;
}

}  // namespace hanim::fuzz
