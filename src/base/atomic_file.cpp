// Temporary-file-and-rename output, for one file and for a command's set of outputs.
#include "base/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace fs = std::filesystem;

namespace {

fs::path temporary_beside(const fs::path& path, const std::string& tag) {
  return path.string() + "." + tag + "." + std::to_string(::getpid());
}

// The same file, whether named alike or not (links, "./a" and "a").
bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

fs::path parent_or_dot(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

}  // namespace

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = temporary_beside(path, "tmp");
  auto discard = [&] {
    std::error_code ec;
    fs::remove(tmp, ec);
  };
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw Error(path.string(), "cannot open for writing");
    try {
      write(os);
    } catch (...) {
      os.close();
      discard();
      throw;
    }
    os.flush();
    if (!os) {
      os.close();
      discard();
      throw Error(path.string(), "write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    discard();
    throw Error(path.string(), "cannot move the finished file into place: " + ec.message());
  }
}

OutputSet::OutputSet(std::vector<fs::path> inputs) : inputs_(std::move(inputs)) {}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  for (const Entry& e : entries_) fs::remove_all(e.temporary, ec);
}

void OutputSet::check_target(const fs::path& target, bool folder) const {
  const std::string name = target.string();
  if (target.empty()) throw Error("output", "an empty path");
  for (const fs::path& in : inputs_)
    if (same_file(target, in))
      throw Error(name, "is an input of this command (" + in.string() + "); refusing to overwrite it");
  for (const Entry& e : entries_)
    if (same_file(target, e.target) || (e.folder && same_file(parent_or_dot(target), e.target)))
      throw Error(name, "is named twice among this command's outputs");
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);
  if (folder) {
    if (fs::exists(status) && !fs::is_directory(status)) throw Error(name, "exists and is not a folder");
  } else if (fs::is_directory(status)) {
    throw Error(name, "is a folder; give a file name");
  }
  const fs::path parent = parent_or_dot(target);
  if (!fs::is_directory(parent, ec)) throw Error(name, "the folder " + parent.string() + " does not exist");
}

fs::path OutputSet::add(const fs::path& target) {
  check_target(target, false);
  const fs::path tmp = temporary_beside(target, "tmp");
  {
    std::ofstream probe(tmp, std::ios::binary | std::ios::trunc);
    if (!probe) throw Error(target.string(), "cannot be written (permission denied or a read-only folder?)");
  }
  entries_.push_back({target, tmp, false});
  return tmp;
}

fs::path OutputSet::add_folder(const fs::path& target) {
  check_target(target, true);
  const fs::path tmp = temporary_beside(target, "tmp");
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (!fs::create_directory(tmp, ec) || ec)
    throw Error(target.string(), "cannot create a folder beside it: " + (ec ? ec.message() : std::string("exists")));
  entries_.push_back({target, tmp, true});
  return tmp;
}

void OutputSet::commit() {
  // Every file move, folders expanded: (temporary, target). A folder that does not exist yet moves whole.
  struct Move {
    fs::path from, to;
  };
  std::vector<Move> moves;
  std::vector<fs::path> emptied_folders;
  for (const Entry& e : entries_) {
    std::error_code ec;
    if (!e.folder) {
      moves.push_back({e.temporary, e.target});
    } else if (!fs::exists(e.target, ec)) {
      moves.push_back({e.temporary, e.target});
    } else {
      for (const auto& f : fs::directory_iterator(e.temporary))
        moves.push_back({f.path(), e.target / f.path().filename()});
      emptied_folders.push_back(e.temporary);
    }
  }
  struct Done {
    fs::path to, backup;  // backup empty: nothing was there before
  };
  std::vector<Done> done;
  auto roll_back = [&] {
    std::error_code ec;
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      if (it->backup.empty())
        fs::remove_all(it->to, ec);
      else
        fs::rename(it->backup, it->to, ec);
    }
  };
  for (const Move& m : moves) {
    std::error_code ec;
    Done d{m.to, {}};
    if (fs::exists(m.to, ec) && !fs::is_directory(m.to, ec)) {
      d.backup = temporary_beside(m.to, "old");
      fs::rename(m.to, d.backup, ec);
      if (ec) {
        roll_back();
        throw Error(m.to.string(), "cannot replace the existing file: " + ec.message());
      }
    }
    fs::rename(m.from, m.to, ec);
    if (ec) {
      if (!d.backup.empty()) {
        std::error_code ec2;
        fs::rename(d.backup, m.to, ec2);
      }
      roll_back();
      throw Error(m.to.string(), "cannot move the finished file into place: " + ec.message());
    }
    done.push_back(d);
  }
  std::error_code ec;
  for (const Done& d : done)
    if (!d.backup.empty()) fs::remove(d.backup, ec);
  for (const fs::path& f : emptied_folders) fs::remove_all(f, ec);
  committed_ = true;
}

CreatedFolders::CreatedFolders(const fs::path& folder) {
  std::error_code ec;
  for (fs::path p = folder; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.push_back(p);
    if (!p.has_parent_path() || p.parent_path() == p) break;
  }
  fs::create_directories(folder, ec);
  if (ec) {
    remove_empty_created();
    throw Error(folder.string(), "cannot create the output folder: " + ec.message());
  }
}

CreatedFolders::~CreatedFolders() {
  if (!kept_) remove_empty_created();
}

void CreatedFolders::remove_empty_created() noexcept {
  std::error_code ec;
  for (const fs::path& p : created_)
    if (fs::is_directory(p, ec) && fs::is_empty(p, ec)) fs::remove(p, ec);
  created_.clear();
}

}  // namespace tpdnet
