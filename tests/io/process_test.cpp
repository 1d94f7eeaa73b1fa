// Children end with swish, however it ends (kill -9 included), and what a
// RemovedOnDeath guards is removed then and kept otherwise; descriptors
// reach the child as the numbers asked for.

#include "io/process.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "io/text_io.hpp"

namespace swish::io {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("swish-process-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

bool alive(pid_t pid) {
  return ::kill(pid, 0) == 0 &&
         io::read_text("/proc/" + std::to_string(pid) + "/stat").find(") Z") == std::string::npos;
}

// Polls `done` for up to `seconds`.
template <typename F>
bool within(double seconds, F done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

// A process (forked from the test) that runs `body` and then waits to be
// killed; its pid.
template <typename F>
pid_t helper(F body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    body();
    while (true) ::pause();
  }
  return pid;
}

void kill_and_reap(pid_t pid, int sig) {
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
}

std::string sh() { return find_program("sh"); }

TEST(Process, ChildrenEndWhenSwishIsKilled) {
  TempDir d;
  const std::string pids = (d.path / "pids").string();
  // One child of each kind: spawn (compare's variants) and spawn_child
  // (ffmpeg, in a process group of its own), each a shell that would sleep
  // for a minute.
  const pid_t parent = helper([&] {
    std::vector<pid_t> kids;
    kids.push_back(spawn({sh(), "-c", "exec sleep 60"}));
    ChildIo io;
    io.own_group = true;
    kids.push_back(spawn_child({sh(), "-c", "exec sleep 61"}, io));
    std::ofstream(pids) << kids[0] << " " << kids[1] << "\n";
  });
  ASSERT_TRUE(within(10, [&] { return fs::exists(pids) && fs::file_size(pids) > 3; }));
  pid_t a = 0, b = 0;
  std::ifstream(pids) >> a >> b;
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  EXPECT_TRUE(alive(a));
  EXPECT_TRUE(alive(b));
  kill_and_reap(parent, SIGKILL);
  EXPECT_TRUE(within(5, [&] { return !alive(a) && !alive(b); }));
}

TEST(Process, DescriptorsArriveAsTheNumbersAskedFor) {
  TempDir d;
  // Sources numbered where the targets are (3 and 4 among them) must not
  // overwrite each other on the way.
  WholeFile three((d.path / "three.txt").string()), four((d.path / "four.txt").string());
  ChildIo io;
  io.fd3 = four.fd();
  io.fd4 = three.fd();
  const pid_t pid = spawn_child({sh(), "-c", "echo to-fd3 >&3; echo to-fd4 >&4"}, io);
  EXPECT_EQ(wait_exit(pid), 0);
  three.commit();
  four.commit();
  EXPECT_EQ(read_text((d.path / "four.txt").string()), "to-fd3");
  EXPECT_EQ(read_text((d.path / "three.txt").string()), "to-fd4");
}

TEST(Process, AProgramThatCannotStartIsSaid) {
  try {
    spawn({"/nonexistent/program"});
    FAIL() << "started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start /nonexistent/program: No such file"), std::string::npos)
        << e.what();
  }
  const Finished f = run_to_end({sh(), "-c", "echo complaint >&2; exit 3"});
  EXPECT_EQ(f.code, 3);
  EXPECT_EQ(f.stderr_text, "complaint\n");
}

TEST(RemovedOnDeath, RemovesWhatItGuardsWhenSwishIsKilled) {
  for (int sig : {SIGKILL, SIGTERM, SIGSEGV}) {
    TempDir d;
    const fs::path folder = d.path / "frames with a space", file = d.path / "a.part";
    fs::create_directories(folder / "inner");
    std::ofstream(folder / "inner" / "frame.png") << "x";
    std::ofstream(file) << "y";
    const pid_t parent = helper([&] {
      static RemovedOnDeath guard({folder.string(), file.string()});
      std::ofstream(d.path / "ready") << "1";
    });
    ASSERT_TRUE(within(10, [&] { return fs::exists(d.path / "ready"); }));
    kill_and_reap(parent, sig);
    EXPECT_TRUE(within(5, [&] { return !fs::exists(folder) && !fs::exists(file); })) << "signal " << sig;
    EXPECT_TRUE(fs::exists(d.path / "ready"));  // only what it guards
  }
}

TEST(RemovedOnDeath, KeepsWhatItGuardsWhenDestroyed) {
  TempDir d;
  const fs::path folder = d.path / "kept";
  fs::create_directories(folder);
  { RemovedOnDeath guard({folder.string()}); }
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // past the guard's wait
  EXPECT_TRUE(fs::exists(folder));
}

}  // namespace
}  // namespace swish::io
