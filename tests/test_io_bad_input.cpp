// Readers' bad input, library level: files without agents, scene keys given twice, and
// messages that stay on one line whatever input they echo.
#include <gtest/gtest.h>

#include <string>

#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/movingai.hpp>
#include <mapf/io/shape_spec.hpp>
#include <mapf/io/text_util.hpp>
#include <mapf/roadmaps/scene.hpp>
#include <mapf/util/input_error.hpp>
#include "io_test_util.hpp"

using namespace mapf;
using mapf::testing::expectInputError;
using mapf::testing::writeScratch;

TEST(IoBadInput, FilesWithoutAgentsAreRefused) {
  for (const std::string& text : {std::string(""), std::string("version 1\n"), std::string("\n \n")}) {
    const std::string scen = writeScratch("none.scen", text);
    expectInputError([&] { readMovingAiScenario(scen); }, scen + ": ", "no agents");
  }
  const std::string tasks = writeScratch("none.xml", "<?xml version=\"1.0\"?>\n<root>\n</root>\n");
  expectInputError([&] { readCcbsTasks(tasks); }, tasks + ":2: ", "no agents");
}

TEST(IoBadInput, SceneKeysGivenTwice) {
  const std::string agents = "agents:\n  - {start: [1, 1], goal: [2, 2], radius: 0.3}\n";
  const struct {
    std::string text;
    std::string where, what;
  } cases[] = {
      {"bounds: [[0, 4], [0, 4]]\ndimension: 2\n" + agents + "dimension: 3\n", "s.yaml:5:",
       "scene: key 'dimension' is given twice (also on line 2)"},
      {"bounds: [[0, 4], [0, 4]]\nagents:\n  - {start: [1, 1], goal: [2, 2], radius: 0.3, radius: 0.4}\n",
       "s.yaml:3:", "agent 0: key 'radius' is given twice"},
      {"bounds: [[0, 4], [0, 4]]\nobstacles:\n  - {type: circle, center: [3, 3], radius: 0.5, type: box}\n" +
           agents,
       "s.yaml:3:", "obstacle 0: key 'type' is given twice"},
      {"bounds: [[0, 4], [0, 4]]\nagents:\n  - start: [1, 1]\n    goal: [2, 2]\n"
       "    shape: {type: disc, radius: 0.3, radius: 0.2}\n",
       "s.yaml:5:", "agent 0: shape: key 'radius' is given twice"},
  };
  for (const auto& c : cases)
    expectInputError([&] { roadmaps::parseScene(c.text, "s.yaml", ""); }, c.where, c.what);
}

TEST(IoBadInput, MessagesStayOnOneLine) {
  EXPECT_EQ(oneLine("a\nb\r\tc\x01\x1b\x7f" "d \xc3\xa9"), "a\\nb\\r\tc\\x01\\x1b\\x7fd \xc3\xa9");
  EXPECT_EQ(oneLine(oneLine("x\ny")), oneLine("x\ny"));  // escaping twice changes nothing
  const InputError e("dir\n/f.txt", 3, "bad token 'a\nb'");
  EXPECT_STREQ(e.what(), "dir\\n/f.txt:3: bad token 'a\\nb'");
  EXPECT_EQ(e.file(), "dir\n/f.txt");  // the file as given, for programs
  // A reader echoing a token with a newline.
  const std::string map = writeScratch("nl.map", "type octile\nheight 2\x01\nwidth 2\nmap\n..\n..\n");
  try {
    readMovingAiMap(map);
    ADD_FAILURE() << "read";
  } catch (const InputError& err) {
    EXPECT_EQ(std::string(err.what()).find('\x01'), std::string::npos) << err.what();
  }
}

TEST(IoBadInput, ShapesAreBoundedWhereTheGeometryStaysExact) {
  EXPECT_NO_THROW(parseShapeSpecText("box:1e50x1e50x1e50"));
  EXPECT_NEAR(parseShapeSpecText("box:1e50x1e50").boundingRadius, 7.0710678118654757e49, 1e35);
  for (const std::string bad : {"box:1e51x1", "disc:1e300", "capsule:1x2e50", "sphere:1e308",
                                "polygon:0,0;1e51,0;0,1", "mesh:0,0,0;1,0,0;0,1,0;0,0,-1e60"})
    EXPECT_THROW(parseShapeSpecText(bad), ShapeSpecError) << bad;
}
