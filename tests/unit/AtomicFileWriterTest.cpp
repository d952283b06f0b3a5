// A case file is never half-written: a writer killed with SIGKILL in the middle of its write, a
// write cut short by a full disk or a file size limit, and a read-only file or folder all leave the
// old file's bytes as they were, with a WriteFailed error naming the file where there is one to
// give. A temporary file left by a killed writer is removed by the next write to the same target,
// and only that: the temporary of a writer still running and every other file stay.
//
// Each check looks at the target's bytes, so a writer that wrote in place would fail it.
#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "model/LoadError.h"
#include "util/AtomicFileWriter.h"

using namespace diaphane;
namespace fs = std::filesystem;

namespace {

const std::string kOldBytes = "{\"format\": \"diaphane-case\", \"old\": true}\n";

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string readBytes(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

std::vector<std::string> entryNames(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Restores a folder's permissions however the test ends, so that it can be removed.
struct PermissionsGuard {
  fs::path folder;
  fs::perms saved = fs::status(folder).permissions();
  ~PermissionsGuard() { fs::permissions(folder, saved); }
};

// What a killed writer left: the size its temporary had grown to when it was killed.
struct Interruption {
  bool killed = false;
  fs::path temporary;
  std::uintmax_t sizeAtKill = 0;
  QString why;
};

// Polls `folder` until the child's temporary file has some but not all of its `total` bytes, or
// the target itself changes (a writer writing in place), then SIGKILLs the child.
Interruption killWhileWriting(pid_t child, const fs::path& target, std::uintmax_t total) {
  Interruption result;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(target.parent_path(), error)) {
      const std::uintmax_t size = fs::file_size(entry.path(), error);
      if (error) continue;
      const bool growing = entry.path() != target && size > 0 && size < total;
      const bool inPlace = entry.path() == target && size != kOldBytes.size();
      if (growing || inPlace) {
        ::kill(child, SIGKILL);
        result.killed = true;
        result.temporary = entry.path();
        result.sizeAtKill = size;
        return result;
      }
    }
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child) {
      result.why = QStringLiteral("the writer finished before it could be killed");
      return result;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  ::kill(child, SIGKILL);
  result.why = QStringLiteral("the writer never started writing");
  return result;
}

// Runs `body` in a forked child; its exit status and what it wrote to the pipe come back.
struct ChildResult {
  int exitCode = -1;
  std::string report;
};

template <typename Body>
ChildResult runInChild(Body body) {
  int pipeEnds[2];
  if (::pipe(pipeEnds) != 0) return {};
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(pipeEnds[0]);
    const std::string report = body();
    (void)!::write(pipeEnds[1], report.data(), report.size());
    ::_exit(report.empty() ? 0 : 1);
  }
  ::close(pipeEnds[1]);
  ChildResult result;
  char buffer[512];
  ssize_t got = 0;
  while ((got = ::read(pipeEnds[0], buffer, sizeof buffer)) > 0)
    result.report.append(buffer, static_cast<std::size_t>(got));
  ::close(pipeEnds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Writes `bytes` over `target` and checks, inside the calling process, that the write failed with
// WriteFailed naming the target and giving `reason`, that the old bytes are still there and that no
// temporary is left. Returns what went wrong, empty when all held.
std::string expectFailedWrite(const fs::path& target, const std::string& bytes,
                              const std::string& reason) {
  std::string problem;
  try {
    AtomicFileWriter::write(target.string(), bytes);
    problem = "the write succeeded; ";
  } catch (const LoadError& error) {
    const std::string message = describe(error.diagnostic());
    if (error.diagnostic().code != DiagnosticCode::WriteFailed)
      problem += "not a WriteFailed error; ";
    if (error.diagnostic().file != target.string()) problem += "the error names another file; ";
    if (message.find(reason) == std::string::npos)
      problem += "the message lacks '" + reason + "': " + message + "; ";
  }
  if (readBytes(target) != kOldBytes) problem += "the old bytes are gone; ";
  if (entryNames(target.parent_path()) != std::vector<std::string>{target.filename().string()}) {
    problem += "the folder holds other files than the target; ";
  }
  return problem;
}

// A private mount namespace (a user namespace too when not root) with a 64 KiB tmpfs on `folder`;
// false where the system allows neither.
bool mountSmallTmpfs(const fs::path& folder) {
  const uid_t uid = ::geteuid();
  const gid_t gid = ::getegid();
  if (uid == 0) {
    if (::unshare(CLONE_NEWNS) != 0) return false;
  } else {
    if (::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0) return false;
    std::ofstream("/proc/self/setgroups") << "deny";
    std::ofstream("/proc/self/uid_map") << "0 " << uid << " 1";
    std::ofstream("/proc/self/gid_map") << "0 " << gid << " 1";
  }
  // Private first, so that the new mount never shows outside this process.
  if (::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return false;
  return ::mount("tmpfs", folder.c_str(), "tmpfs", 0, "size=64k") == 0;
}

constexpr int kNoMountNamespace = 77;

}  // namespace

class AtomicFileWriterTest : public QObject {
  Q_OBJECT
 private slots:
  void aWriterKilledHalfwayLeavesTheOldFile() {
    QTemporaryDir dir;
    const fs::path target = fs::path(dir.path().toStdString()) / "case.diaphane.json";
    writeBytes(target, kOldBytes);
    // Large enough that writing and flushing it takes far longer than one poll.
    constexpr std::uintmax_t kTotal = 256ULL << 20;
    const pid_t child = ::fork();
    if (child == 0) {
      const std::string bytes(kTotal, 'n');
      try {
        AtomicFileWriter::write(target.string(), bytes);
      } catch (...) {
        ::_exit(2);
      }
      ::_exit(0);
    }
    const Interruption interruption = killWhileWriting(child, target, kTotal);
    int status = 0;
    ::waitpid(child, &status, 0);
    QVERIFY2(interruption.killed, qPrintable(interruption.why));
    QVERIFY(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    QVERIFY(interruption.sizeAtKill < kTotal);
    qInfo("killed the writer with %llu of %llu bytes written",
          static_cast<unsigned long long>(interruption.sizeAtKill),
          static_cast<unsigned long long>(kTotal));
    QCOMPARE(readBytes(target), kOldBytes);
    // The killed writer's temporary stays until the next write to the same target removes it.
    QVERIFY(interruption.temporary.filename().string().starts_with(".case.diaphane.json.writing-"));
    QVERIFY(fs::exists(interruption.temporary));
    AtomicFileWriter::write(target.string(), "new\n");
    QCOMPARE(readBytes(target), std::string("new\n"));
    QCOMPARE(entryNames(target.parent_path()), std::vector<std::string>{"case.diaphane.json"});
  }

  void onlyDeadWritersTemporariesAreRemoved() {
    QTemporaryDir dir;
    const fs::path folder(dir.path().toStdString());
    const fs::path target = folder / "case.diaphane.json";
    writeBytes(target, kOldBytes);
    const std::vector<std::string> kept{".case.diaphane.json.backup",           // the user's own
                                        ".case.diaphane.json.writing-toolong",  // not mkstemp's
                                        ".other.json.writing-abc123",           // another target's
                                        ".case.diaphane.json.writing-live01"};  // a living writer's
    for (const std::string& name : kept) writeBytes(folder / name, "partial");
    writeBytes(folder / ".case.diaphane.json.writing-dead01", "partial");
    // A writer still running holds the lock on its temporary.
    const int live = ::open((folder / ".case.diaphane.json.writing-live01").c_str(), O_RDONLY);
    QVERIFY(live >= 0 && ::flock(live, LOCK_EX) == 0);
    AtomicFileWriter::write(target.string(), "new\n");
    ::close(live);
    std::vector<std::string> expected = kept;
    expected.push_back("case.diaphane.json");
    std::sort(expected.begin(), expected.end());
    QCOMPARE(entryNames(folder), expected);
    QCOMPARE(readBytes(target), std::string("new\n"));
  }

  // A real short write: a file size limit (RLIMIT_FSIZE, with SIGXFSZ ignored) makes write()
  // stop after 64 KiB and then fail with EFBIG, as a full disk fails with ENOSPC.
  void aWriteCutShortBySizeLimitLeavesTheOldFile() {
    QTemporaryDir dir;
    const fs::path target = fs::path(dir.path().toStdString()) / "case.diaphane.json";
    writeBytes(target, kOldBytes);
    const ChildResult result = runInChild([&target] {
      const rlimit limit{64 << 10, RLIM_INFINITY};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) return std::string("setrlimit failed");
      ::signal(SIGXFSZ, SIG_IGN);
      return expectFailedWrite(target, std::string(1 << 20, 'n'), std::strerror(EFBIG));
    });
    QVERIFY2(result.exitCode == 0, result.report.c_str());
    QCOMPARE(readBytes(target), kOldBytes);
    QCOMPARE(entryNames(target.parent_path()), std::vector<std::string>{"case.diaphane.json"});
  }

  // A really full file system: a 64 KiB tmpfs in a private mount namespace, where the system
  // allows one (root, or unprivileged user namespaces).
  void aFullDiskLeavesTheOldFile() {
    QTemporaryDir dir;
    const fs::path folder = fs::path(dir.path().toStdString()) / "small";
    fs::create_directory(folder);
    const ChildResult result = runInChild([&folder]() -> std::string {
      if (!mountSmallTmpfs(folder)) ::_exit(kNoMountNamespace);
      const fs::path target = folder / "case.diaphane.json";
      writeBytes(target, kOldBytes);
      if (readBytes(target) != kOldBytes) return "cannot write the old file on the tmpfs";
      return expectFailedWrite(target, std::string(1 << 20, 'n'), std::strerror(ENOSPC));
    });
    if (result.exitCode == kNoMountNamespace) QSKIP("no mount namespace here for a small tmpfs");
    QVERIFY2(result.exitCode == 0, result.report.c_str());
  }

  void aReadOnlyFileIsNotReplaced() {
    QTemporaryDir dir;
    const fs::path target = fs::path(dir.path().toStdString()) / "case.diaphane.json";
    writeBytes(target, kOldBytes);
    fs::permissions(target, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const std::string problem = expectFailedWrite(target, "new\n", "the file is read-only");
    QVERIFY2(problem.empty(), problem.c_str());
  }

  void aFileInAReadOnlyFolderIsNotReplaced() {
    QTemporaryDir dir;
    const fs::path folder = fs::path(dir.path().toStdString()) / "locked";
    fs::create_directory(folder);
    const fs::path target = folder / "case.diaphane.json";
    writeBytes(target, kOldBytes);
    const PermissionsGuard guard{folder};
    fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                fs::perms::group_exec | fs::perms::others_read |
                                fs::perms::others_exec);
    const std::string problem = expectFailedWrite(target, "new\n", "its folder is read-only");
    QVERIFY2(problem.empty(), problem.c_str());
  }
};

QTEST_GUILESS_MAIN(AtomicFileWriterTest)
#include "AtomicFileWriterTest.moc"
