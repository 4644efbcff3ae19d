// XmlDocument: where an element's start tag is. libxml2 reports the line where a start tag *ends*;
// parsing makes lineOf() the line of its '<' and columnOf() that '<''s exact column, also for tags
// written over several lines and for same-named tags nested on one line.
#include "core/xml_document.h"

#include <gtest/gtest.h>

using namespace hanim;

namespace {

const xmlNode* nth(const xmlNode* parent, const char* name, int k) {
  for (const xmlNode* c = parent->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && nodeName(c) == name && k-- == 0) return c;
  return nullptr;
}

}  // namespace

TEST(XmlDocumentPlaces, MultiLineStartTagPointsAtItsLessThanSign) {
  // line 1: <a>
  // line 2: "  <b x='1'"      <- '<' of b at column 3
  // line 3: "     y='2'/>"    <- libxml2's line for b
  // line 4: " <c/><d"         <- c at column 2, d's '<' at column 6
  // line 5: "   z='3'>"
  // line 6: "</d></a>"
  const XmlDocument d =
      XmlDocument::parseMemory("<a>\n  <b x='1'\n     y='2'/>\n <c/><d\n   z='3'>\n</d></a>\n", "m.xml");
  const xmlNode* b = child(d.root(), "b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(lineOf(b), 2);
  EXPECT_EQ(d.columnOf(b), 3);
  const xmlNode* c = child(d.root(), "c");
  EXPECT_EQ(lineOf(c), 4);
  EXPECT_EQ(d.columnOf(c), 2);
  const xmlNode* dd = child(d.root(), "d");
  EXPECT_EQ(lineOf(dd), 4);
  EXPECT_EQ(d.columnOf(dd), 6);
  EXPECT_EQ(lineOf(d.root()), 1);
  EXPECT_EQ(d.columnOf(d.root()), 1);
}

TEST(XmlDocumentPlaces, SameNamedTagsOnOneLine) {
  // "<g><g><g/></g> <g/></g>": the outer g at column 1, its child g at 4, the grandchild at 7,
  // the outer's second child g at 16 (counting: <g><g><g/></g> is 14 characters, then a space).
  const XmlDocument d = XmlDocument::parseMemory("<g><g><g/></g> <g/></g>\n", "g.xml");
  const xmlNode* g1 = nth(d.root(), "g", 0);
  const xmlNode* g2 = nth(d.root(), "g", 1);
  ASSERT_TRUE(g1 && g2);
  EXPECT_EQ(d.columnOf(d.root()), 1);
  EXPECT_EQ(d.columnOf(g1), 4);
  EXPECT_EQ(d.columnOf(nth(g1, "g", 0)), 7);
  EXPECT_EQ(d.columnOf(g2), 16);
}

TEST(XmlDocumentPlaces, AttributeValueWithGreaterThanAndNewlines) {
  // '>' may appear in an attribute value, '<' may not: the tag still starts at line 2, column 2.
  const XmlDocument d = XmlDocument::parseMemory("<r>\n <e a='x > y'\n b='\n'/>\n</r>\n", "e.xml");
  const xmlNode* e = child(d.root(), "e");
  EXPECT_EQ(lineOf(e), 2);
  EXPECT_EQ(d.columnOf(e), 2);
}

TEST(XmlDocumentPlaces, TranscodedDocumentKeepsTheStartLine) {
  // ISO-8859-1 input is converted to UTF-8 by libxml2, so byte offsets differ from the source: the
  // line is still the '<''s (newlines are the same), the column comes from searching that line.
  const std::string text = "<?xml version='1.0' encoding='ISO-8859-1'?>\n<r t='\xe9'>\n <e\n  a='1'/>\n</r>\n";
  const XmlDocument d = XmlDocument::parseMemory(text, "latin1.xml");
  const xmlNode* e = child(d.root(), "e");
  EXPECT_EQ(lineOf(e), 3);
  EXPECT_EQ(d.columnOf(e), 2);
}
