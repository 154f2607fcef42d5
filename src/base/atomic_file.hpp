// Output files that never appear half-written: one file written to a temporary beside it and renamed
// (write_file_atomically), and a set of a run's outputs that appear together or not at all (OutputSet).
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace tpdnet {

// Calls `write` with a stream to a temporary file and renames it to `path` when `write` returns and
// the stream is good. On any failure (including an exception from `write`) the temporary file is
// removed, `path` is left as it was, and tpdnet::Error is thrown naming the path.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

inline void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  write_file_atomically(path, [&](std::ostream& os) { os << text; });
}

// The outputs of one command. Each is declared before the work that produces it (add, add_folder):
// the path is checked then (not an input of the run, not named twice, its folder exists, writable) and
// a temporary is created beside it, which the writer fills. commit() renames every temporary into
// place; a file that a rename would replace is kept aside until all renames succeeded and restored
// otherwise. Destroyed without commit (an error, a failed solve), the set removes its temporaries and
// nothing else: a file the command did not create is never deleted or changed.
class OutputSet {
 public:
  // `inputs`: files the command reads; no output may be one of them.
  explicit OutputSet(std::vector<std::filesystem::path> inputs = {});
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Declares the output file `target`; returns the temporary path to write it to.
  std::filesystem::path add(const std::filesystem::path& target);
  // Declares an output folder (created if missing; files in it that the command does not write are
  // kept); returns a temporary folder to write its files into.
  std::filesystem::path add_folder(const std::filesystem::path& target);
  // Moves every output into place (all or none).
  void commit();

 private:
  struct Entry {
    std::filesystem::path target, temporary;
    bool folder = false;
  };
  void check_target(const std::filesystem::path& target, bool folder) const;
  std::vector<std::filesystem::path> inputs_;
  std::vector<Entry> entries_;
  bool committed_ = false;
};

// An output folder and the missing folders above it, created for a command's outputs. Destroyed before
// keep() (the command failed), it removes the folders it created, deepest first, where they are empty:
// a failed command leaves no folder behind, and never one it did not make.
class CreatedFolders {
 public:
  explicit CreatedFolders(const std::filesystem::path& folder);
  ~CreatedFolders();
  CreatedFolders(const CreatedFolders&) = delete;
  CreatedFolders& operator=(const CreatedFolders&) = delete;
  void keep() { kept_ = true; }

 private:
  void remove_empty_created() noexcept;
  std::vector<std::filesystem::path> created_;  // deepest first
  bool kept_ = false;
};

}  // namespace tpdnet
