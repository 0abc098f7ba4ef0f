#include <mapf/io/input_file.hpp>

#include <fstream>

#include <sys/stat.h>

#include <mapf/util/input_error.hpp>

namespace mapf {

namespace {
InputError tooLarge(const std::string& path) {
  return InputError(path, 0, "larger than 1 GiB, the largest input file read");
}
}  // namespace

std::string readInputFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path, 0, "cannot open file");
  if (S_ISDIR(st.st_mode)) throw InputError(path, 0, "is a directory, not a file");
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode))
    throw InputError(path, 0, "not a regular file but a device, which may never end");
  if (S_ISREG(st.st_mode) && st.st_size > kMaxInputBytes) throw tooLarge(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  // Read in blocks, so that a pipe that never ends stops at the size limit.
  std::string text;
  char block[1 << 16];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    text.append(block, static_cast<size_t>(in.gcount()));
    if (static_cast<long long>(text.size()) > kMaxInputBytes) throw tooLarge(path);
  }
  if (in.bad()) throw InputError(path, 0, "cannot read file");
  return text;
}

}  // namespace mapf
