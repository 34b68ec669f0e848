// The file dialog's logic: folders first then filtered files, sorted without regard to case,
// hidden entries left out, ".." navigation, joining typed names, and what confirming a name does
// in each mode. An unreadable or missing folder is an error in the listing, never a crash.

#include "ui/file_listing.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace ks::ui;

struct TempFolder {
  fs::path path;
  TempFolder() {
    path = fs::temp_directory_path() / ("ks_" + std::to_string(::getpid()) + "_file_listing");
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::permissions(path / "locked", fs::perms::owner_all, ec);
    fs::remove_all(path, ec);
  }
  void file(const std::string& name, const std::string& text = "x") const {
    std::ofstream(path / name) << text;
  }
};

std::vector<std::string> names(const FolderListing& l) {
  std::vector<std::string> out;
  for (const FileEntry& e : l.entries) out.push_back(e.folder ? e.name + "/" : e.name);
  return out;
}

}  // namespace

TEST_CASE("a listing shows folders first, then the files of the filter, sorted by name") {
  const TempFolder t;
  fs::create_directories(t.path / "zeta");
  fs::create_directories(t.path / "Alpha");
  fs::create_directories(t.path / ".hidden_folder");
  t.file("b.json", "12345");
  t.file("A.JSON");
  t.file("c.bvh");
  t.file(".hidden.json");
  t.file("notes.txt");
  const FolderListing l = list_folder(t.path.string(), {".json"});
  CHECK(l.error.empty());
  CHECK(l.folder == t.path.string());
  CHECK(names(l) == std::vector<std::string>{"Alpha/", "zeta/", "A.JSON", "b.json"});
  CHECK(l.entries[3].size == 5);
  CHECK(names(list_folder(t.path.string(), {".json", ".bvh"})) ==
        std::vector<std::string>{"Alpha/", "zeta/", "A.JSON", "b.json", "c.bvh"});
  CHECK(list_folder(t.path.string(), {}).entries.size() == 6);  // no filter: every file
  // The same folder spelled with a trailing slash or "." parts.
  CHECK(list_folder(t.path.string() + "/./", {".json"}).folder == t.path.string());
}

TEST_CASE("a missing or unreadable folder is a listing with an error, not a crash") {
  const TempFolder t;
  const FolderListing missing = list_folder((t.path / "nope").string(), {".json"});
  CHECK(missing.entries.empty());
  CHECK(missing.error.find("nope") != std::string::npos);
  t.file("plain.json");
  CHECK_FALSE(list_folder((t.path / "plain.json").string(), {}).error.empty());  // not a folder
  fs::create_directories(t.path / "locked");
  fs::permissions(t.path / "locked", fs::perms::none);
  if (::geteuid() != 0) {  // root reads every folder
    const FolderListing locked = list_folder((t.path / "locked").string(), {});
    CHECK_FALSE(locked.error.empty());
    CHECK(locked.entries.empty());
  }
  // A broken link is shown as a file when its name passes the filter.
  fs::create_symlink(t.path / "gone.json", t.path / "link.json");
  CHECK(names(list_folder(t.path.string(), {".json"})) ==
        std::vector<std::string>{"locked/", "link.json", "plain.json"});
}

TEST_CASE("going up, joining names and adding the extension") {
  CHECK(parent_folder("/a/b/c") == "/a/b");
  CHECK(parent_folder("/a/b/c/") == "/a/b");
  CHECK(parent_folder("/a") == "/");
  CHECK(parent_folder("/") == "/");
  CHECK(join_path("/a/b", "c.json") == "/a/b/c.json");
  CHECK(join_path("/a/b", "../c.json") == "/a/c.json");
  CHECK(join_path("/a/b", "/x/y.json") == "/x/y.json");
  CHECK(join_path("/a/b", "") == "/a/b");
  CHECK(join_path("/a/b", "sub/") == "/a/b/sub");
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    CHECK(join_path("/a", "~/p.json") == (fs::path(home) / "p.json").lexically_normal().string());
  }
  CHECK(has_extension("Duet.JSON", {".json"}));
  CHECK_FALSE(has_extension("json", {".json"}));
  CHECK_FALSE(has_extension("duet.json.bak", {".json"}));
  CHECK(has_extension("anything", {}));
  CHECK(ensure_extension("/a/duet", ".json", {".json"}) == "/a/duet.json");
  CHECK(ensure_extension("/a/duet.JSON", ".json", {".json"}) == "/a/duet.JSON");
  CHECK(ensure_extension("", ".json", {".json"}).empty());
  CHECK(format_size(512) == "512 B");
  CHECK(format_size(3 * 1024 + 512) == "3.5 KB");
  CHECK(format_size(12u * 1024 * 1024) == "12.0 MB");
}

TEST_CASE("confirming a name: go into folders, open what exists, save into folders that exist") {
  const TempFolder t;
  fs::create_directories(t.path / "clips");
  t.file("duet.json");
  t.file("clips/a.bvh");
  const std::string folder = t.path.string();
  using Kind = FileChoice::Kind;
  const std::vector<std::string> json{".json"};

  FileChoice c = choose_path(FileDialogMode::open, folder, "duet.json", json, ".json");
  CHECK(c.kind == Kind::accept);
  CHECK(c.path == (t.path / "duet.json").string());
  c = choose_path(FileDialogMode::open, folder, "clips", json, ".json");
  CHECK(c.kind == Kind::navigate);
  CHECK(c.path == (t.path / "clips").string());
  c = choose_path(FileDialogMode::open, folder, "missing.json", json, ".json");
  CHECK(c.kind == Kind::reject);
  CHECK(c.error.find("missing.json") != std::string::npos);
  CHECK(choose_path(FileDialogMode::open, folder, "", json, ".json").kind == Kind::reject);

  c = choose_path(FileDialogMode::save, folder, "new", json, ".json");
  CHECK(c.kind == Kind::accept);
  CHECK(c.path == (t.path / "new.json").string());
  CHECK(choose_path(FileDialogMode::save, folder, "duet.json", json, ".json").kind ==
        Kind::accept);  // replacing is allowed (saves are atomic)
  c = choose_path(FileDialogMode::save, folder, "nowhere/new.json", json, ".json");
  CHECK(c.kind == Kind::reject);
  CHECK(c.error.find("nowhere") != std::string::npos);

  // Adding clips takes files and folders; an empty name is the folder shown.
  c = choose_path(FileDialogMode::add_inputs, folder, "clips", {".bvh"}, "");
  CHECK(c.kind == Kind::accept);
  CHECK(c.path == (t.path / "clips").string());
  c = choose_path(FileDialogMode::add_inputs, (t.path / "clips").string(), "", {".bvh"}, "");
  CHECK(c.kind == Kind::accept);
  CHECK(c.path == (t.path / "clips").string());
  CHECK(choose_path(FileDialogMode::add_inputs, folder, "b.bvh", {".bvh"}, "").kind ==
        Kind::reject);
}
