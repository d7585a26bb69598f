// The output layer's directory outputs (software/io/output_set.hpp): file-name patterns, and the
// checks of output directories against each other (docs/robustness.md, "Output paths").
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "config/config.hpp"
#include "io/output_set.hpp"

namespace fs = std::filesystem;
using demvp::ConfigError;
using demvp::io::common_name;
using demvp::io::names_match;
using demvp::io::OutputSet;

namespace {

// A fresh directory under the system's temporary one, removed at the end.
class Scratch {
 public:
  Scratch() {
    std::string t = (fs::temp_directory_path() / "demvp-outset.XXXXXX").string();
    m_dir = ::mkdtemp(t.data());
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(m_dir, ec);
  }
  std::string operator/(const std::string& name) const { return m_dir + "/" + name; }

 private:
  std::string m_dir;
};

// The message of the ConfigError check() throws, "" when it passes.
std::string refusal(const OutputSet& s) {
  try {
    s.check();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OutputSet, PatternsMatchOneOrMoreDigits) {
  EXPECT_TRUE(names_match({"step_#.vtk"}, "step_00000001.vtk"));
  EXPECT_TRUE(names_match({"step_#.vtk"}, "step_7.vtk"));
  EXPECT_FALSE(names_match({"step_#.vtk"}, "step_.vtk"));
  EXPECT_FALSE(names_match({"step_#.vtk"}, "step_1a.vtk"));
  EXPECT_FALSE(names_match({"step_#.vtk"}, "step_1.vtk.tmp"));
  EXPECT_TRUE(names_match({"report.json", "log.txt"}, "log.txt"));
  EXPECT_FALSE(names_match({"report.json"}, "report.jso"));
}

TEST(OutputSet, CommonNameOfTwoPatterns) {
  EXPECT_EQ(common_name("step_#.vtk", "step_#.png"), "");
  EXPECT_EQ(common_name("step_#.vtk", "step_#.vtk"), "step_0.vtk");
  EXPECT_EQ(common_name("a#", "a12"), "a12");
  EXPECT_EQ(common_name("x_#", "x_1#"), "x_10");
  EXPECT_EQ(common_name("a#b", "a1#"), "");
  EXPECT_EQ(common_name("contacts_#.vtk", "step_#.vtk"), "");
}

TEST(OutputSet, DirectoriesShareOneOnlyWhenTheirFilesCannotClash) {
  Scratch t;
  {  // the platform's four directory outputs on one directory: no name in common
    OutputSet s;
    s.dir("--outdir", t / "d", {"report.json", "config.ini", "log.txt", "summary.txt"}, false);
    s.dir("--vtk-dir", t / "d", {"particles.pvd", "step_#.vtk"});
    s.dir("--png-dir", t / "d", {"step_#.png"});
    s.dir("--checkpoint-dir", t / "d", {"checkpoint-#.ckpt"});
    EXPECT_EQ(refusal(s), "");
  }
  {  // a name both write
    OutputSet s;
    s.dir("--a-dir", t / "e", {"index.json", "frame_#.dat"});
    s.dir("--b-dir", t / "e/.", {"frame_#.dat"});
    const std::string why = refusal(s);
    EXPECT_NE(why.find("--a-dir"), std::string::npos) << why;
    EXPECT_NE(why.find("--b-dir"), std::string::npos) << why;
    EXPECT_NE(why.find("'frame_0.dat'"), std::string::npos) << why;
    EXPECT_FALSE(fs::exists(t / "e")) << "a refused set created its directories";
  }
  {  // one's file is the other's temporary name
    OutputSet s;
    s.dir("--a-dir", t / "f", {"data"});
    s.dir("--b-dir", t / "f", {"data.tmp"});
    EXPECT_NE(refusal(s).find("'data.tmp'"), std::string::npos);
  }
}

TEST(OutputSet, NoPathOnAFileADirectoryOutputWrites) {
  Scratch t;
  {  // a directory output that is a file another one writes
    OutputSet s;
    s.dir("--vtk-dir", t / "d", {"particles.pvd"});
    s.dir("--png-dir", t / "d/particles.pvd", {"step_#.png"});
    const std::string why = refusal(s);
    EXPECT_NE(why.find("--png-dir"), std::string::npos) << why;
    EXPECT_NE(why.find("--vtk-dir"), std::string::npos) << why;
  }
  {  // ... or lies inside one
    OutputSet s;
    s.dir("--vtk-dir", t / "d", {"particles.pvd"});
    s.dir("--png-dir", t / "d/particles.pvd/png", {"step_#.png"});
    EXPECT_NE(refusal(s).find("'particles.pvd'"), std::string::npos);
  }
  {  // a file output on a directory output's path
    OutputSet s;
    s.file("--report", t / "r");
    s.dir("--outdir", t / "r", {"report.json"}, false);
    EXPECT_NE(refusal(s).find("--report"), std::string::npos);
    OutputSet u;
    u.file("--report", t / "r");
    u.dir("--vtk-dir", t / "r/vtk", {"step_#.vtk"});
    EXPECT_NE(refusal(u).find("on the path of --vtk-dir"), std::string::npos);
  }
}

TEST(OutputSet, ANewRunFolderIsTheRunsAlone) {
  Scratch t;
  OutputSet s;
  s.new_dir("the run folder", t / "runs/0001", {"report.json"});
  s.dir("--vtk-dir", t / "runs/0001/vtk", {"step_#.vtk"});
  const std::string why = refusal(s);
  EXPECT_NE(why.find("lies inside the run folder"), std::string::npos) << why;
  OutputSet u;
  u.new_dir("the run folder", t / "runs/0001", {"report.json"});
  u.file("--report", t / "r.json");
  EXPECT_EQ(refusal(u), "");
  EXPECT_FALSE(fs::exists(t / "runs/0001")) << "new_dir is made by the executable, not by check()";
}

TEST(OutputSet, AMissingDirectoryNeedsADirectoryOnItsPath) {
  Scratch t;
  ASSERT_TRUE(std::system(("touch '" + (t / "plain") + "'").c_str()) == 0);
  OutputSet s;
  s.dir("--outdir", t / "plain/sub", {"report.json"}, false);
  const std::string why = refusal(s);
  EXPECT_NE(why.find("is a regular file, not a directory"), std::string::npos) << why;
}
