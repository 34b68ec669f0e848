#pragma once
// The logic of the file dialog, without drawing: listing a folder (folders first, then the files
// that pass the filter, each group sorted by name without regard to case), going up, joining a
// typed name to the folder and giving a saved file its extension. Never throws: an unreadable
// folder is a listing with an error.

#include <cstdint>
#include <string>
#include <vector>

namespace ks::ui {

/// One row of a folder listing.
struct FileEntry {
  /// The file or folder's name (no folder part).
  std::string name;
  /// True for a folder (or a link to one).
  bool folder = false;
  /// Size in bytes (0 for folders and when it cannot be read).
  uintmax_t size = 0;
};

/// What a folder holds, as the dialog shows it.
struct FolderListing {
  /// The folder listed, absolute and normalised.
  std::string folder;
  /// Folders, then files, each sorted by name; hidden entries (names starting with '.') are
  /// left out.
  std::vector<FileEntry> entries;
  /// Why the folder could not be read, or empty. Entries read before an error are kept.
  std::string error;
};

/// True when `name` ends with one of `extensions` (each with its dot, e.g. ".json"), compared
/// without regard to case; an empty list accepts every name.
bool has_extension(const std::string& name, const std::vector<std::string>& extensions);

/// Lists `folder`: every sub-folder and the files that have one of `extensions`.
FolderListing list_folder(const std::string& folder, const std::vector<std::string>& extensions);

/// The folder above `folder` (the root stays the root).
std::string parent_folder(const std::string& folder);

/// The path a name typed in the dialog stands for: an absolute name as it is, "~/..." in the
/// home folder, anything else inside `folder`; "." and ".." are resolved.
std::string join_path(const std::string& folder, const std::string& name);

/// `path` with `extension` (e.g. ".json") added unless it already has one of `extensions`.
std::string ensure_extension(const std::string& path, const std::string& extension,
                             const std::vector<std::string>& extensions);

/// What the dialog is for.
enum class FileDialogMode {
  /// Pick an existing file.
  open,
  /// Name a file to write (it may exist; saves replace files atomically).
  save,
  /// Pick an existing file or folder (e.g. BVH clips for the library).
  add_inputs,
};

/// What confirming the dialog with a typed or picked name does.
struct FileChoice {
  /// What happens.
  enum class Kind {
    /// The name is a folder to go into; `path` is that folder.
    navigate,
    /// The dialog is done; `path` is the chosen file or folder.
    accept,
    /// The name cannot be used; `error` says why.
    reject,
  };
  /// What happens.
  Kind kind = Kind::reject;
  /// The folder to go into, or the chosen path.
  std::string path;
  /// Why the name was refused.
  std::string error;
};

/// Resolves the name typed in `folder` (see join_path) for a dialog of `mode` that shows files
/// with `extensions`; a saved file gets `default_extension` when it has none of them. In
/// add_inputs mode an empty name picks `folder` itself.
FileChoice choose_path(FileDialogMode mode, const std::string& folder, const std::string& name,
                       const std::vector<std::string>& extensions,
                       const std::string& default_extension);

/// A file size for people: "512 B", "3.4 KB", "12.0 MB".
std::string format_size(uintmax_t bytes);

}  // namespace ks::ui
