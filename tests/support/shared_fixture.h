#pragma once
// Inputs built once per test run and shared by its test processes. CTest runs every case as a
// process of its own, so a suite's SetUpTestSuite would otherwise build the same demos and models
// once per case. scripts/test.sh sets ANYACT_TEST_SHARED_DIR to a folder of the run's own (removed
// when the run ends), so nothing outlives the binaries that built it; without it, each process
// builds its own copy in its temporary directory.
//
//   const std::string dir = testing::SharedFixture("train_policy", [](const std::string& d) {
//     ASSERT_EQ(RunAnyact({"datagen", ..., "--out", d + "/arm7.h5"}, d + "/datagen.log"), 0);
//   });
//
// `build` fills the folder under an exclusive lock, once: a build that fails (a gtest failure or
// an exception) leaves no completion mark, so the next process builds again and fails visibly.
// Users read the folder and never write into it.

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

namespace anyact::testing {

inline std::string SharedFixture(const std::string& name,
                                 const std::function<void(const std::string& dir)>& build) {
  const char* run = std::getenv("ANYACT_TEST_SHARED_DIR");
  const std::string dir = run != nullptr && *run != '\0'
                              ? std::string(run) + "/" + name
                              : ::testing::TempDir() + name + "_" + std::to_string(getpid());
  std::filesystem::create_directories(std::filesystem::path(dir).parent_path());
  struct Lock {
    int fd;
    ~Lock() {
      if (fd >= 0) ::close(fd);  // closing releases the flock
    }
  } lock{::open((dir + ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644)};
  if (lock.fd < 0 || ::flock(lock.fd, LOCK_EX) != 0) {
    ADD_FAILURE() << "cannot lock " << dir << ".lock";
    return dir;
  }
  const std::string complete = dir + "/.complete";
  if (std::filesystem::exists(complete)) return dir;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  build(dir);
  if (!::testing::Test::HasFailure()) std::ofstream(complete) << "built\n";
  return dir;
}

}  // namespace anyact::testing
