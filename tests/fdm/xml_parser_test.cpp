// libfdm's own XML parser (xml/parser.cpp): what well-formed XML 1.0 it reads, and that every
// refusal names the file and the line.
#include <catch2/catch.hpp>

#include <string>

#include "fdm/error.hpp"
#include "xml/document_impl.hpp"
#include "xml/element.hpp"

using Catch::Matchers::Contains;

namespace {

// The line an XmlError names, or -1 if none was thrown.
int error_line(const std::string& text, const std::string& file, std::string* message = nullptr) {
  try {
    (void)fdm::xml::load_string(text, file);
  } catch (const fdm::XmlError& e) {
    CHECK(e.file() == file);
    if (message) *message = e.message();
    return e.line();
  }
  return -1;
}

}  // namespace

TEST_CASE("xml parser: elements, attributes, text, CDATA, references", "[fdm][xml]") {
  const auto doc = fdm::xml::load_string(
      "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n"
      "<!-- licence -->\r\n"
      "<?xml-stylesheet type=\"text/xsl\" href=\"x.xsl\"?>\r\n"
      "<root a = 'one' b=\"t&#65;&#x42;&lt;&amp;&quot;\" c=\"x\ty\nz\">\r\n"
      "  <x unit=\"FT\"> 12.5 </x><?pi inside?>\n"
      "  <y><![CDATA[a<b&c]]> tail &apos;</y>\n"
      "  <empty/>\n"
      "  <x>2</x>\n"
      "</root>\n"
      "<!-- trailing comment --> <?end?>\n",
      "doc.xml");
  const fdm::xml::Element root = doc.root();
  CHECK(root.name() == "root");
  CHECK(root.line() == 4);
  CHECK(root.attribute("a") == "one");
  CHECK(root.attribute("b") == "tAB<&\"");
  CHECK(root.attribute("c") == "x y z");  // attribute white space normalised (XML 1.0 3.3.3)
  CHECK_FALSE(root.has_attribute("d"));
  const fdm::xml::Element x = root.required_child("x");
  CHECK(x.line() == 6);  // the root tag spans lines 4-5 (a newline in c=)
  CHECK(x.number("M") == Approx(12.5 * 0.3048));
  CHECK(root.required_child("y").text() == "a<b&c tail '");
  CHECK(root.required_child("empty").text().empty());
  CHECK(root.children("x").size() == 2);
  CHECK(x.next_sibling("x").number() == 2.0);
  CHECK(x.next_sibling().name() == "y");
  CHECK(x.parent().name() == "root");
  CHECK_FALSE(root.parent());
  CHECK_FALSE(root.child("missing"));
}

TEST_CASE("xml parser: DOCTYPE internal entities expand, line numbers stay the file's", "[fdm][xml]") {
  const auto doc = fdm::xml::load_string(
      "<?xml version=\"1.0\"?>\n<!DOCTYPE r [\n  <!-- <!ENTITY no \"x\"> -->\n  <!ENTITY a \"<v>7</v>\">\n]>\n"
      "<r>\n&a;\n<w>&#x263A;</w></r>\n",
      "ent.xml");
  CHECK(doc.root().line() == 6);
  CHECK(doc.root().required_child("v").number() == 7.0);
  CHECK(doc.root().required_child("w").text() == "\xE2\x98\xBA");
  std::string message;
  CHECK(error_line("<!DOCTYPE r [ <!ENTITY a \"1\"> ]>\n<r>\n&no;</r>", "u.xml", &message) == 3);
  CHECK_THAT(message, Contains("undeclared entity '&no;'"));
}

TEST_CASE("xml parser: malformed documents are refused with file and line", "[fdm][xml]") {
  std::string message;
  CHECK(error_line("<a>\n<b>\n</a>\n", "m1.xml", &message) == 3);
  CHECK_THAT(message, Contains("malformed XML") && Contains("</a> closes <b> opened at line 2"));
  CHECK(error_line("<a>\n<b>\n", "m2.xml", &message) >= 2);
  CHECK_THAT(message, Contains("<b> opened at line 2 is not closed"));
  CHECK(error_line("<a/>\n<b/>\n", "m3.xml", &message) == 2);
  CHECK_THAT(message, Contains("one root element"));
  CHECK(error_line("<a x=\"1\"\n x=\"2\"/>", "m4.xml", &message) == 2);
  CHECK_THAT(message, Contains("'x' given twice"));
  CHECK(error_line("<a>\n<b x=1/></a>", "m5.xml", &message) == 2);
  CHECK_THAT(message, Contains("must be quoted"));
  CHECK(error_line("<a>\nfish & chips</a>", "m6.xml", &message) == 2);
  CHECK_THAT(message, Contains("&amp;"));
  CHECK(error_line("<a>\n<!-- open\n</a>", "m7.xml", &message) == 2);
  CHECK_THAT(message, Contains("unterminated comment"));
  CHECK(error_line("<a>\n<![CDATA[ x </a>", "m8.xml", &message) == 2);
  CHECK_THAT(message, Contains("CDATA"));
  CHECK(error_line("<!-- c -->\n<?xml version=\"1.0\"?>\n<a/>", "m9.xml", &message) == 2);
  CHECK_THAT(message, Contains("only allowed at the very start"));
  CHECK(error_line("<a>\n<?x never closed </a>", "m10.xml", &message) == 2);
  CHECK_THAT(message, Contains("unterminated processing instruction"));
  CHECK(error_line("<a>\n<? x?></a>", "m11.xml", &message) == 2);
  CHECK_THAT(message, Contains("without a target name"));
  CHECK(error_line("<a>\n<b>&#xZZ;</b></a>", "m12.xml", &message) == 2);
  CHECK_THAT(message, Contains("bad character reference"));
  CHECK(error_line("  \n <!-- only a comment -->\n", "m13.xml", &message) == 1);
  CHECK_THAT(message, Contains("no root element"));
  CHECK(error_line("<a>\n< b/></a>", "m14.xml", &message) == 2);
  CHECK(error_line("<a>\n<b c=\"<\"/></a>", "m15.xml", &message) == 2);
}

TEST_CASE("xml parser: text pieces and comments keep their lines", "[fdm][xml]") {
  const auto doc = fdm::xml::load_string("<t>\n  1 2\n  <!-- two\n lines -->  3\n  4</t>", "lines.xml");
  const fdm::xml::Element t = doc.root();
  const auto& nodes = t.document()->nodes;
  std::vector<std::pair<fdm::xml::Node::Kind, int>> seen;
  for (std::int32_t i = t.raw()->first_child; i != fdm::xml::Node::kNone; i = nodes[static_cast<std::size_t>(i)].next_sibling) {
    seen.emplace_back(nodes[static_cast<std::size_t>(i)].kind, nodes[static_cast<std::size_t>(i)].line);
  }
  REQUIRE(seen.size() == 3);
  CHECK(seen[0] == std::make_pair(fdm::xml::Node::Kind::Text, 1));  // starts right after <t>
  CHECK(seen[1] == std::make_pair(fdm::xml::Node::Kind::Comment, 3));
  CHECK(seen[2] == std::make_pair(fdm::xml::Node::Kind::Text, 4));
  CHECK(t.numbers() == std::vector<double>{1, 2, 3, 4});
}

TEST_CASE("xml parser: a JSBSim-style prolog (stylesheet PI, external DOCTYPE, namespaced attributes)", "[fdm][xml]") {
  const auto doc = fdm::xml::load_string(
      "<?xml version=\"1.0\"?>\n"
      "<?xml-stylesheet type=\"text/xsl\" href=\"http://jsbsim.sourceforge.net/JSBSim.xsl\"?>\n"
      "<!DOCTYPE fdm_config SYSTEM \"http://jsbsim.sf.net/JSBSim.dtd\">\n"
      "<!-- a licence block -->\n"
      "<fdm_config name=\"x\" xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
      "    xsi:noNamespaceSchemaLocation=\"http://jsbsim.sourceforge.net/JSBSim.xsd\">\n"
      "  <metrics><wingarea unit=\"FT2\"> 174.0 </wingarea></metrics>\n"
      "</fdm_config>\n",
      "jsbsim_style.xml");
  CHECK(doc.root().name() == "fdm_config");
  CHECK(doc.root().line() == 5);
  CHECK(doc.root().attribute("xsi:noNamespaceSchemaLocation") == "http://jsbsim.sourceforge.net/JSBSim.xsd");
  const fdm::xml::Element area = doc.root().required_child("metrics").required_child("wingarea");
  CHECK(area.line() == 7);
  CHECK(area.number("FT2") == 174.0);
  // A <!DOCTYPE inside a comment is not one; a second one after the root is refused.
  CHECK(fdm::xml::load_string("<!-- <!DOCTYPE no [ -->\n<r/>", "c.xml").root().name() == "r");
  CHECK(error_line("<r/>\n<!DOCTYPE r>\n", "late.xml") == 2);
}
