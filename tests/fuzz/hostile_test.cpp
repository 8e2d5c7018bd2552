// Hostile files (issue 16): an alias bomb, deep nesting, huge numbers, a NUL byte, invalid UTF-8
// and a 100 MB file are each refused by `taskframe check` with FILE[:LINE:COL]: error, exit 2,
// in bounded memory (the child's peak resident size, from wait4).
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int exit = -1;
  std::string err;
  long max_rss_kib = 0;
};

Outcome check(const fs::path& file) {
  const fs::path err = file.string() + ".err";
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(fd, 2);
    execl(TASKFRAME_BINARY, TASKFRAME_BINARY, "check", file.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str(), usage.ru_maxrss};
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "taskframe_hostile_test";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

/// Peak memory allowed to the child: the sanitizer build's runtime alone takes some tens of MB.
constexpr long kMaxRssKib = 300 * 1024;

}  // namespace

TEST_CASE("Hostile files are refused with a position, exit 2, in bounded memory") {
  struct Case {
    std::string name, text, message;
  };
  // A billion laughs: 9 levels of 10 aliases of the level below (10^9 values expanded).
  std::ostringstream bomb_text;  // (a stream: GCC 12 warns falsely on chains of string +)
  bomb_text << "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 9; ++level) {
    bomb_text << "a" << level << ": &a" << level << " [";
    for (int k = 0; k < 10; ++k) bomb_text << (k ? ", " : "") << "*a" << level - 1;
    bomb_text << "]\n";
  }
  const std::string bomb = bomb_text.str();
  const std::string robot_head = "name: r\ngravity: [0, 0, -9.81]\nlinks:\n";
  const std::string deep = std::string(5000, '[').append(5000, ']').append("\n");
  const std::string huge =
      std::string(robot_head)
          .append("  - name: l1\n    joint: {type: revolute, axis: [0, 0, 1]}\n    mass: 1e999\n");
  const std::string nul = std::string(robot_head).append("  - na\0me: l1\n", 14);
  const std::string utf8 = std::string(robot_head).append("  - name: l\xC3\x28\n");
  const std::vector<Case> cases = {
      {"bomb.yaml", bomb,
       ": error: the file has more than 1000000 values once its aliases are expanded"},
      {"deep.yaml", deep, ":2:1: error: the file nests lists and maps too deeply"},
      {"huge.yaml", huge, ":6:11: error: link 'l1' mass must be a number, not '1e999'"},
      {"nul.yaml", nul, ":4:7: error: the file has a NUL byte"},
      {"utf8.yaml", utf8, ":4:12: error: the file is not valid UTF-8 text"},
  };
  for (const Case& c : cases) {
    const fs::path file = write(c.name, c.text);
    const Outcome o = check(file);
    INFO(c.name << ": " << o.err);
    CHECK(o.exit == 2);
    CHECK(o.err.rfind(file.string() + c.message, 0) == 0);
    CHECK(o.max_rss_kib < kMaxRssKib);
  }
  // 100 MB (sparse): refused by its size, unread.
  const fs::path big = write("big.yaml", "name: big\n");
  fs::resize_file(big, 100u << 20);
  const Outcome o = check(big);
  CHECK(o.exit == 2);
  CHECK(o.err == big.string() +
                     ": error: the file has 100 MiB; task and robot files are read up to 16 MiB\n");
  CHECK(o.max_rss_kib < kMaxRssKib);
}
