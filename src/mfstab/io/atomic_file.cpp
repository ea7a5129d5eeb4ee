#include "mfstab/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace mfstab {

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(errno) +
                               " (does the folder exist and is it writable?)");
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("writing '" + tmp + "' failed: " + std::strerror(errno));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot move '" + tmp + "' to '" + path + "': " + why);
  }
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::vector<std::string> parts;
  try {
    for (const auto& [path, content] : files) {
      if (fs::is_directory(path))
        throw std::runtime_error("cannot write '" + path + "': it is a folder");
      write_file_atomically(path + ".part", content);
      parts.push_back(path + ".part");
    }
  } catch (...) {
    for (const std::string& p : parts)
      fs::remove(p);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(parts[i], files[i].first, ec);
    if (ec) {
      for (std::size_t k = 0; k < files.size(); ++k)
        fs::remove(k < i ? files[k].first : parts[k], ec);
      throw std::runtime_error("cannot write '" + files[i].first + "': " + ec.message() +
                               "; none of its outputs was written");
    }
  }
}

} // namespace mfstab
