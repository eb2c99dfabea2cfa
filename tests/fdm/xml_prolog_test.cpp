// The XML loader reads every well-formed prolog JSBSim's files use: the XML declaration, then
// comments, processing instructions (<?xml-stylesheet?> below a licence block, as in JSBSim's
// own aircraft and scripts) and white space in any order around the DOCTYPE; processing
// instructions inside the document too. Line numbers stay those of the file. Files that are not
// well-formed (a second XML declaration, an unterminated processing instruction) are refused
// naming the file and line.
#include <catch2/catch.hpp>

#include <string>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/script.hpp"
#include "test_paths.hpp"
#include "xml/element.hpp"

using Catch::Matchers::Contains;

namespace {

// The message of the XmlError that loading `text` throws, with its line.
std::pair<int, std::string> load_error(const std::string& text) {
  try {
    (void)fdm::xml::load_string(text, "bad.xml");
  } catch (const fdm::XmlError& e) {
    CHECK(e.file() == "bad.xml");
    return {e.line(), e.message()};
  }
  FAIL("no XmlError for:\n" << text);
  return {0, {}};
}

}  // namespace

TEST_CASE("xml prolog: a stylesheet processing instruction after a comment block loads, lines kept", "[fdm][xml]") {
  const std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"      // 1
      "<!--\n"                                          // 2
      "  licence text with <?xml-like?> words\n"        // 3
      "-->\n"                                           // 4
      "<?xml-stylesheet type=\"text/xsl\"\n"            // 5
      "    href=\"http://jsbsim.sf.net/JSBSim.xsl\"?>\n"  // 6
      "<fdm_config name=\"x\">\n"                       // 7
      "  <metrics>\n"                                   // 8
      "    <wingarea unit=\"FT2\"> 174 </wingarea>\n"   // 9
      "  </metrics>\n"                                  // 10
      "</fdm_config>\n";
  const auto doc = fdm::xml::load_string(text, "c172.xml");
  const auto root = doc.root();
  CHECK(root.name() == "fdm_config");
  CHECK(root.line() == 7);
  const auto area = root.required_child("metrics").required_child("wingarea");
  CHECK(area.line() == 9);
  CHECK(area.number("FT2") == 174.0);
}

TEST_CASE("xml prolog: comments, PIs and a DOCTYPE in any order XML 1.0 allows", "[fdm][xml]") {
  SECTION("no XML declaration, PI first, then a comment and the DOCTYPE with an entity") {
    const auto doc = fdm::xml::load_string(
        "<?xml-stylesheet href=\"a.xsl\" type=\"text/xsl\"?>\n<!-- c -->\n<!DOCTYPE r [ <!ENTITY v \"42\"> ]>\n"
        "<?another pi?>\n<r>\n<x>&v;</x>\n</r>\n<!-- trailing --><?trailing pi?>\n",
        "order.xml");
    CHECK(doc.root().child("x").number() == 42.0);
    CHECK(doc.root().child("x").line() == 6);
  }
  SECTION("a '<!DOCTYPE' written inside a comment before the real one is not taken for it") {
    const auto doc = fdm::xml::load_string(
        "<?xml version=\"1.0\"?>\n<!-- see <!DOCTYPE notes> -->\n<!DOCTYPE r [ <!ENTITY v \"7\"> ]>\n<r><x>&v;</x></r>",
        "comment.xml");
    CHECK(doc.root().child("x").number() == 7.0);
  }
  SECTION("processing instructions inside the document, between elements") {
    const auto doc = fdm::xml::load_string(
        "<?xml version=\"1.0\"?>\n<r>\n  <?editor fold?>\n  <x>1.5</x>\n  <?editor\n   unfold?>\n  <y>2.5</y>\n</r>",
        "inner.xml");
    CHECK(doc.root().child("x").number() == 1.5);
    CHECK(doc.root().child("y").number() == 2.5);
    CHECK(doc.root().child("y").line() == 7);
  }
  SECTION("CDATA and comments that hold '<?' are left alone") {
    const auto doc = fdm::xml::load_string(
        "<?xml version=\"1.0\"?>\n<!-- <?x?> --><r><d><![CDATA[a <?b?> c]]></d></r>", "cdata.xml");
    CHECK(doc.root().child("d").text() == "a <?b?> c");
  }
}

TEST_CASE("xml prolog: not well-formed files are refused naming file and line", "[fdm][xml]") {
  {
    const auto [line, message] = load_error("<!-- first -->\n<?xml version=\"1.0\"?>\n<r/>\n");
    CHECK(line == 2);
    CHECK_THAT(message, Contains("XML declaration") && Contains("start of the file"));
  }
  {
    const auto [line, message] = load_error("<?xml version=\"1.0\"?>\n<r>\n<?pi never closed\n</r>\n");
    CHECK(line == 3);
    CHECK_THAT(message, Contains("unterminated processing instruction"));
  }
  {
    const auto [line, message] = load_error("<?xml version=\"1.0\"?>\n<r>\n<x></y>\n</r>\n");
    CHECK(line == 3);
    CHECK_THAT(message, Contains("malformed XML"));
  }
}

TEST_CASE("xml prolog: a run script with a stylesheet after its comment block loads and runs", "[fdm][xml][script]") {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<!--\n  a script as JSBSim ships them\n-->\n"
      "<?xml-stylesheet type=\"text/xsl\" href=\"http://jsbsim.sf.net/JSBSimScript.xsl\"?>\n"
      "<runscript name=\"styled\">\n  <use aircraft=\"tactical_uav\" initialize=\"cruise\"/>\n"
      "  <run start=\"0\" end=\"0.5\" dt=\"0.01\">\n"
      "    <event name=\"throttle\"><condition>simulation/sim-time-sec ge 0.2</condition>\n"
      "      <set name=\"fcs/throttle-cmd-norm\" value=\"0.75\"/></event>\n  </run>\n</runscript>\n";
  const fdm::Script script = fdm::Script::load_string(text, "styled.xml");
  CHECK(script.end_time_s() == 0.5);
  fdm::Model model = script.make_model(test_paths::source_dir() / "data");
  fdm::ScriptRunner runner(script, model);
  runner.run_to_end();
  CHECK(runner.fire_count(0) == 1);
  CHECK(model.property("fcs/throttle-cmd-norm") == 0.75);
}
