// The web view's file mapping (server/static_files.hpp): the files under the web root and their
// types, and every target that could reach outside it refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "server/static_files.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;

class StaticFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(root_ / "js");
    std::ofstream(root_ / "index.html") << "<!doctype html>";
    std::ofstream(root_ / "js" / "fleet.js") << "\"use strict\";";
    std::ofstream(dir_.path() / "secret.txt") << "not for the web";
    std::ofstream(root_ / ".hidden") << "no";
    fs::create_symlink(dir_.path() / "secret.txt", root_ / "link.txt");
  }

  ScratchDir dir_;
  const fs::path root_ = dir_.path() / "web";
};

TEST_F(StaticFiles, ServesTheFilesOfTheWebRootWithTheirTypes) {
  const server::StaticResponse index = server::static_file(root_, "GET", "/");
  EXPECT_EQ(index.status, 200u);
  EXPECT_EQ(index.body, "<!doctype html>");
  EXPECT_EQ(index.content_type, "text/html; charset=utf-8");
  const server::StaticResponse script = server::static_file(root_, "GET", "/js/fleet.js?v=2");
  EXPECT_EQ(script.status, 200u);
  EXPECT_EQ(script.content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(server::static_file(root_, "HEAD", "/index.html").body, "");
  EXPECT_EQ(server::content_type_of("x.bin"), "application/octet-stream");
}

TEST_F(StaticFiles, RefusesWhatCouldReachOutsideTheRoot) {
  for (const char* target :
       {"/../secret.txt", "/js/../../secret.txt", "/%2e%2e/secret.txt", "/.hidden", "//secret.txt",
        "/js/", "secret.txt", "/a\\b", "/index.html\r\n"}) {
    EXPECT_EQ(server::static_file(root_, "GET", target).status, 400u) << target;
  }
  // A link inside the root to a file outside it is not followed out.
  EXPECT_EQ(server::static_file(root_, "GET", "/link.txt").status, 404u);
  EXPECT_EQ(server::static_file(root_, "GET", "/missing.js").status, 404u);
  EXPECT_EQ(server::static_file(dir_.path() / "nowhere", "GET", "/").status, 404u);
  EXPECT_EQ(server::static_file(root_, "POST", "/").status, 405u);
}

}  // namespace
}  // namespace lf::test
