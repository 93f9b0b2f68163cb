// phong share: the file it writes holds exactly the scene's files, in the folder's layout, and
// nothing of the scene can act as code in the page (docs/WEB.md "A scene as one file").
#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>

#include "support.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::runCommand;
using test::shellQuote;
using test::TempDir;
using test::writeFile;

// A stand-in for phong.html: its place for a scene and the bundled scenes' block.
constexpr const char* kPage =
    "<!doctype html><title>phong</title>\n"
    "<script type=\"application/octet-stream\" id=\"phong-scene\"></script>\n"
    "<script type=\"application/octet-stream\" id=\"phong-bundled-a\" data-size=\"3\">AAAA</script>\n"
    "<script type=\"application/octet-stream\" id=\"phong-bundled-b\" data-size=\"3\">AAAA</script>\n"
    "<script>let page = 1;</script>\n";

struct Shared {
  test::CommandResult run;
  std::string html;
  std::string settings;                       // the block's data-scene attribute, as written
  std::map<std::string, std::string> files;  // the .zip's entries
};

std::string fromBase64(std::string_view text) {
  std::string out;
  uint32_t v = 0;
  int bits = 0;
  for (char c : text) {
    const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = c ? std::strchr(digits, c) : nullptr;
    if (!at) continue;
    v = v << 6 | static_cast<uint32_t>(at - digits);
    if ((bits += 6) >= 8) out += static_cast<char>(v >> (bits -= 8) & 0xff);
  }
  return out;
}

// Runs `phong share ARGS` in `cwd` with the stand-in page and reads back what it wrote.
Shared share(const fs::path& cwd, const std::string& args, const fs::path& page) {
  Shared s;
  const fs::path out = page.parent_path() / "shared.html";
  s.run = runCommand("cd " + shellQuote(cwd.string()) + " && " + shellQuote(PHONG_BINARY) +
                     " share " + args + " --page " + shellQuote(page.string()) + " -o " +
                     shellQuote(out.string()));
  if (s.run.exitCode != 0) return s;
  s.html = readFile(out);
  const std::string open = "id=\"phong-scene\" data-scene=\"";
  const size_t at = s.html.find(open);
  if (at == std::string::npos) return s;
  const size_t quote = s.html.find('"', at + open.size());
  s.settings = s.html.substr(at + open.size(), quote - at - open.size());
  const size_t end = s.html.find("</script>", quote);
  const std::string zip = fromBase64(s.html.substr(quote + 2, end - quote - 2));
  archive* a = archive_read_new();
  archive_read_support_format_zip(a);
  EXPECT_EQ(archive_read_open_memory(a, zip.data(), zip.size()), ARCHIVE_OK) << archive_error_string(a);
  archive_entry* entry = nullptr;
  while (archive_read_next_header(a, &entry) == ARCHIVE_OK) {
    std::string bytes(static_cast<size_t>(archive_entry_size(entry)), '\0');
    archive_read_data(a, bytes.data(), bytes.size());
    s.files[archive_entry_pathname(entry)] = bytes;
  }
  archive_read_free(a);
  return s;
}

std::vector<std::string> names(const Shared& s) {
  std::vector<std::string> out;
  for (const auto& [name, bytes] : s.files) out.push_back(name);
  return out;
}

TEST(Share, HoldsTheFilesTheSceneReadAndNoOther) {
  TempDir dir;
  const fs::path scene = dir / "course";
  const std::string sm = test::copyDefaultScene(scene);
  writeFile(scene / "notes.txt", "not part of the scene");
  writeFile(scene / "textures" / "unused.tga", "not read");
  // A texture RM.txt names outside the folder: it comes along, the layout kept.
  fs::create_directories(dir / "shared_textures");
  fs::copy_file(scene / "textures" / "bricks.tga", dir / "shared_textures" / "bricks.tga");
  std::string rm = readFile(scene / "RM.txt");
  ASSERT_NE(rm.find("textures/bricks.tga"), std::string::npos);
  rm.replace(rm.find("textures/bricks.tga"), 19, "../shared_textures/bricks.tga");
  writeFile(scene / "RM.txt", rm);
  writeFile(dir / "page.html", kPage);

  const Shared s = share(scene, "SM.txt --time 2 --effect bw --set light.1.COLOR=0.5,0.5,0.5",
                         dir / "page.html");
  ASSERT_EQ(s.run.exitCode, 0) << s.run.output;
  const std::vector<std::string> held = names(s);
  const std::string root = dir.path().filename().string() + "/";
  for (const char* f : {"course/SM.txt", "course/RM.txt", "course/models/torus.nfg",
                        "course/textures/ground.tga", "shared_textures/bricks.tga",
                        "course/textures/materials/sky_px.tga"})
    EXPECT_TRUE(s.files.count(root + f)) << f << " not in: " << testing::PrintToString(held);
  for (const auto& [name, bytes] : s.files) {
    EXPECT_EQ(name.find("notes.txt"), std::string::npos) << name;
    EXPECT_EQ(name.find("unused"), std::string::npos) << name;
    EXPECT_EQ(name.find("course/textures/bricks.tga"), std::string::npos) << name;
    EXPECT_EQ(name.rfind(root, 0), 0u) << name;
  }
  // The SM.txt as edited, the others as they are; each listed with its size as it is written.
  EXPECT_NE(s.files.at(root + "course/SM.txt"), sm);
  EXPECT_EQ(s.files.at(root + "course/RM.txt"), rm);
  EXPECT_TRUE(s.run.lineHas({"course/models/torus.nfg", "KB"})) << s.run.output;
  EXPECT_TRUE(s.run.lineHas({"shared_textures/bricks.tga"})) << s.run.output;
  // The settings the page opens it with.
  EXPECT_NE(s.settings.find("&quot;sm&quot;:&quot;course/SM.txt&quot;"), std::string::npos) << s.settings;
  EXPECT_NE(s.settings.find("&quot;time&quot;:2"), std::string::npos) << s.settings;
  EXPECT_EQ(s.settings.find("&quot;effect&quot;:-1"), std::string::npos) << s.settings;
  // The bundled scenes' block is left out; the rest of the page is as it was.
  EXPECT_EQ(s.html.find("phong-bundled"), std::string::npos);
  EXPECT_NE(s.html.find("<script>let page = 1;</script>"), std::string::npos);
}

TEST(Share, NamesThatLookLikeMarkupStayData) {
  TempDir dir;
  const std::string markup = "x\" onload=\"alert(1)' <img src=x onerror=alert(2)>";
  test::copyDefaultScene(dir / markup);
  writeFile(dir / "page.html", kPage);
  const Shared s = share(dir / markup, "SM.txt", dir / "page.html");
  ASSERT_EQ(s.run.exitCode, 0) << s.run.output;
  // Only the page's own markup: the name is escaped in the settings and inside the .zip.
  EXPECT_EQ(s.html.find("<img"), std::string::npos);
  EXPECT_EQ(s.settings.find_first_of("\"'<>"), std::string::npos) << s.settings;
  size_t scripts = 0;
  for (size_t at = 0; (at = s.html.find("<script", at)) != std::string::npos; ++at) ++scripts;
  EXPECT_EQ(scripts, 2u);  // the scene's block and the page's script
  EXPECT_NE(s.settings.find("x\\&quot; onload=\\&quot;alert(1)&#39; &lt;img src=x onerror=alert(2)&gt;"),
            std::string::npos)
      << s.settings;
  EXPECT_TRUE(s.files.count(markup + "/SM.txt")) << testing::PrintToString(names(s));
}

TEST(Share, RefusesWhatItCannotWrite) {
  TempDir dir;
  test::copyDefaultScene(dir / "s");
  writeFile(dir / "page.html", kPage);
  writeFile(dir / "other.html", "<!doctype html><p>not phong's page</p>");
  const std::string phong = shellQuote(PHONG_BINARY);
  const std::string in = "cd " + shellQuote((dir / "s").string()) + " && " + phong + " share SM.txt ";
  test::CommandResult r = runCommand(in + "--page ../page.html -o out.png");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.has("expected a name ending in .html")) << r.output;
  r = runCommand(in + "--page ../other.html -o out.html");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.has("is not phong's page")) << r.output;
  r = runCommand(in + "--page ../page.html --effect nosuch -o out.html");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.has("no effect 'nosuch'")) << r.output;
  writeFile(dir / "s" / "SM.txt", "#Objects: 1\nID 0\nMODEL 99\n");
  r = runCommand(in + "--page ../page.html -o out.html");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(fs::exists(dir / "s" / "out.html"));
}

}  // namespace
}  // namespace phong
