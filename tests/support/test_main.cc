// The main of every test binary: each test process gets a temporary directory of its own, so two
// checkouts testing on one host (or two cases of one binary) never share a path.
// ::testing::TempDir() reads TEST_TMPDIR, which this sets; the folder is removed when every test
// passed and kept, with its path printed, when one failed.

#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* outer = std::getenv("TMPDIR");
  std::string dir = std::string(outer && *outer ? outer : "/tmp") + "/anyact-test-XXXXXX";
  if (mkdtemp(dir.data()) == nullptr) {
    std::perror(("test main: cannot make a temporary directory from " + dir).c_str());
    return 2;
  }
  setenv("TEST_TMPDIR", dir.c_str(), 1);
  const int rc = RUN_ALL_TESTS();
  if (rc == 0) {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  } else {
    std::fprintf(stderr, "test main: files of the failed run kept in %s\n", dir.c_str());
  }
  return rc;
}
