#include <mapf/io/output_file.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <mapf/util/input_error.hpp>

namespace mapf {

namespace {

std::string why(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

// The file a path names once symbolic links are followed (the path itself when it does not
// exist yet, or when it is a dangling link: then the link's target is created).
std::string resolved(const std::string& path) {
  char* real = ::realpath(path.c_str(), nullptr);
  if (real) {
    std::string r = real;
    std::free(real);
    return r;
  }
  char buf[4096];
  const ssize_t n = ::readlink(path.c_str(), buf, sizeof buf - 1);
  if (n <= 0) return path;
  std::string target(buf, static_cast<size_t>(n));
  if (target[0] == '/') return target;
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? target : path.substr(0, slash + 1) + target;
}

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

bool writeAll(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

void writeInPlace(const std::string& given, const std::string& target, const std::string& text) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw InputError(given, 0, why("cannot open for writing"));
  const bool ok = writeAll(fd, text);
  const int err = errno;
  const bool closed = ::close(fd) == 0;
  if (!ok || !closed) {
    errno = ok ? errno : err;
    throw InputError(given, 0, why("cannot write"));
  }
}

void replaceAtomically(const std::string& given, const std::string& target, const std::string& text,
                       const struct stat* old) {
  const std::string folder = folderOf(target);
  const std::string base = target.substr(target.find_last_of('/') + 1);
  std::string pattern = folder + "/." + base + ".XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw InputError(given, 0, why("cannot create a temporary file beside it"));
  const std::string tmp = name.data();
  mode_t mode = 0666;
  if (old) {
    mode = old->st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode &= ~mask;
  }
  bool ok = ::fchmod(fd, mode) == 0 && writeAll(fd, text);
  const int err = errno;
  ok = (::close(fd) == 0) && ok;
  if (!ok || ::rename(tmp.c_str(), target.c_str()) != 0) {
    const int e = ok ? errno : err;
    ::unlink(tmp.c_str());
    errno = e;
    throw InputError(given, 0, why("cannot write"));
  }
}

// What an output path names, once links are followed: nothing yet, a regular file, or
// something else that exists (a device, a FIFO); a folder is refused here.
struct OutputTarget {
  std::string file;
  bool exists = false;
  struct stat st {};
  bool regular() const { return !exists || S_ISREG(st.st_mode); }
};

OutputTarget locate(const std::string& path) {
  if (path.empty()) throw InputError(path, 0, "an empty output path");
  OutputTarget t;
  t.file = resolved(path);
  t.exists = ::stat(t.file.c_str(), &t.st) == 0;
  if (t.exists && S_ISDIR(t.st.st_mode)) throw InputError(path, 0, "is a folder, not a file");
  return t;
}

}  // namespace

void checkOutputPath(const std::string& path) {
  const OutputTarget t = locate(path);
  if (!t.regular()) {
    if (::access(t.file.c_str(), W_OK) != 0) throw InputError(path, 0, why("cannot write"));
    return;
  }
  const std::string folder = folderOf(t.file);
  struct stat fs;
  if (::stat(folder.c_str(), &fs) != 0 || !S_ISDIR(fs.st_mode))
    throw InputError(path, 0, "its folder " + folder + " does not exist");
  if (::access(folder.c_str(), W_OK) != 0) throw InputError(path, 0, why("cannot write in its folder"));
}

void writeOutputFile(const std::string& path, const std::string& text) {
  const OutputTarget t = locate(path);
  if (!t.regular()) return writeInPlace(path, t.file, text);
  replaceAtomically(path, t.file, text, t.exists ? &t.st : nullptr);
}

}  // namespace mapf
