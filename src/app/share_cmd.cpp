#include "app/share_cmd.h"

#include <archive.h>
#include <archive_entry.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/engine_paths.h"
#include "app/exit_status.h"
#include "app/render_cmd.h"
#include "formats/sm_edit.h"
#include "scene/paths.h"
#include "scene/post_effects.h"
#include "scene/scene_package.h"

namespace phong {
namespace fs = std::filesystem;

namespace {

// The page's empty block that a shared scene fills (web/index.html).
constexpr std::string_view kSlot = R"(<script type="application/octet-stream" id="phong-scene"></script>)";

// The blocks of the bundled scenes' bytes, one a scene (web/single.cjs).
constexpr std::string_view kBundledScene = R"(<script type="application/octet-stream" id="phong-bundled-)";

// The largest file read: the loader has read each of the scene's within its own, smaller limits
// (a mesh at most 1 GiB), and the page is some megabytes.
constexpr size_t kMaxFile = size_t(1) << 30;

struct Entry {
  std::string name;  // in the archive: the folder's name, then the path from the folder
  std::string bytes;
};

// The entries as a .zip (deflated); empty with `error` set when libarchive fails.
std::string zipOf(const std::vector<Entry>& entries, std::string& error) {
  std::string out;
  std::unique_ptr<archive, decltype(&archive_write_free)> a(archive_write_new(), archive_write_free);
  const auto write = [](archive*, void* into, const void* bytes, size_t n) -> la_ssize_t {
    static_cast<std::string*>(into)->append(static_cast<const char*>(bytes), n);
    return static_cast<la_ssize_t>(n);
  };
  if (archive_write_set_format_zip(a.get()) != ARCHIVE_OK ||
      archive_write_open(a.get(), &out, nullptr, write, nullptr) != ARCHIVE_OK) {
    error = archive_error_string(a.get());
    return {};
  }
  for (const Entry& e : entries) {
    std::unique_ptr<archive_entry, decltype(&archive_entry_free)> entry(archive_entry_new(),
                                                                        archive_entry_free);
    archive_entry_set_pathname(entry.get(), e.name.c_str());
    archive_entry_set_size(entry.get(), static_cast<la_int64_t>(e.bytes.size()));
    archive_entry_set_filetype(entry.get(), AE_IFREG);
    archive_entry_set_perm(entry.get(), 0644);
    if (archive_write_header(a.get(), entry.get()) != ARCHIVE_OK ||
        archive_write_data(a.get(), e.bytes.data(), e.bytes.size()) !=
            static_cast<la_ssize_t>(e.bytes.size())) {
      error = archive_error_string(a.get());
      return {};
    }
  }
  if (archive_write_close(a.get()) != ARCHIVE_OK) {
    error = archive_error_string(a.get());
    return {};
  }
  return out;
}

std::string sizeText(size_t bytes) {
  char b[32];
  if (bytes < 10 * 1024)
    std::snprintf(b, sizeof b, "%zu bytes", bytes);
  else
    std::snprintf(b, sizeof b, "%.1f KB", static_cast<double>(bytes) / 1024.0);
  return b;
}

}  // namespace

std::string escapeHtml(std::string_view text) {
  std::string out;
  for (char c : text) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  return out;
}

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k)
      v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

fs::path sharePage() {
  const fs::path dir = executableDir();
  for (const fs::path& p : {dir / "phong.html", dir / ".." / "build-web" / "phong.html",
                            dir / ".." / "share" / "phong" / "phong.html"}) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.lexically_normal();
  }
  return {};
}

void addShareOptions(CLI::App* cmd, ShareArgs& args) {
  cmd->add_option("-o,--output", args.output, "the HTML file to write (NAME.html)")->required();
  cmd->add_option("--page", args.page,
                  "the page to write the scene into (default: build-web/phong.html as "
                  "scripts/web.sh builds it, or the installed one)");
  addSizeOption(cmd, args.size);
  cmd->add_option("--time", args.time, "the time it opens at, in seconds");
  cmd->add_flag("--paused", args.paused, "open paused (default: playing)");
}

int runShare(const LoadOptions& options, const ShareArgs& args) {
  const std::optional<Size> size = sizeOrComplain(args.size, "share");
  if (!size) return kUsage;
  if (fs::path(args.output).extension() != ".html") {
    std::cerr << "phong share: -o " << args.output << ": expected a name ending in .html\n";
    return kUsage;
  }
  const fs::path pagePath = args.page.empty() ? sharePage() : fs::path(args.page);
  if (pagePath.empty()) {
    std::cerr << "phong share: no page to write the scene into: build it with "
                 "'bash scripts/web.sh' (it writes build-web/phong.html), or give one with --page\n";
    return kUsage;
  }
  std::string why;
  const std::optional<std::string> page = readFile(pagePath, kMaxFile, why);
  const size_t slot = page ? page->find(kSlot) : std::string::npos;
  if (slot == std::string::npos) {
    std::cerr << "phong share: " << pagePath.string()
              << (page ? " is not phong's page (it has no place for a scene): expected the "
                         "phong.html scripts/web.sh writes"
                       : ": cannot read it: " + why)
              << "\n";
    return kUsage;
  }

  Diagnostics diags;
  std::optional<Scene> scene = loadScene(options, diags);
  std::cerr << format(diags);
  if (!scene || diags.hasErrors()) {
    std::cerr << "phong share: the scene is not valid\n";
    return kBadInput;
  }
  std::optional<size_t> effect;
  if (!options.effect.empty()) {
    effect = findEffect(scene->effects, options.effect);
    if (!effect) {
      std::cerr << "phong share: no effect '" << options.effect
                << "': expected one of " << effectList(scene->effects) << "\n";
      return kUsage;
    }
  }

  // The scene's own files (the page has the engine's shaders), under the folder holding them all.
  const ScenePackage package = scenePackage(*scene, options.engineShaders);

  std::vector<Entry> entries;
  size_t bytes = 0;
  const fs::path sm = fs::absolute(scene->smPath).lexically_normal();
  for (const fs::path& f : package.files) {
    std::optional<std::string> data = readFile(f, kMaxFile, why);
    if (!data) {
      std::cerr << "phong share: cannot read " << f.string() << ": " << why << "\n";
      return kBadInput;
    }
    if (f == sm && !options.edits.empty()) {
      Diagnostics edited;
      std::optional<std::string> text = editSm(*data, scene->smPath.string(), options.edits, edited);
      if (!text) {
        std::cerr << format(edited);
        return kBadInput;
      }
      *data = std::move(*text);
    }
    bytes += data->size();
    std::cout << "  " << package.relative(f) << "  " << sizeText(data->size()) << "\n";
    entries.push_back({package.name + "/" + package.relative(f), std::move(*data)});
  }
  std::string error;
  const std::string zip = zipOf(entries, error);
  if (zip.empty()) {
    std::cerr << "phong share: cannot pack the files: " << error << "\n";
    return kGraphics;
  }

  const std::string settings = pageSettingsJson(
      package, *scene,
      {options.bases, effect ? static_cast<int>(*effect) : -1, args.time, args.paused, size->width,
       size->height});
  std::string html = page->substr(0, slot) +
                     R"(<script type="application/octet-stream" id="phong-scene" data-scene=")" +
                     escapeHtml(settings) + "\">" + base64(zip) + "</script>" +
                     page->substr(slot + kSlot.size());
  // The bundled scenes' blocks: a shared page shows its own scene only.
  for (size_t from; (from = html.find(kBundledScene)) != std::string::npos;) {
    const size_t to = html.find("</script>\n", from);
    if (to == std::string::npos) break;
    html.erase(from, to + std::string_view("</script>\n").size() - from);
  }
  std::ofstream out(args.output, std::ios::binary);
  out << html;
  out.close();
  if (!out) {
    std::cerr << "phong share: cannot write " << args.output << "\n";
    return kUsage;
  }
  std::cout << "phong share: " << args.output << ": " << sizeText(html.size()) << ", "
            << entries.size() << " files of " << sizeText(bytes) << " (" << package.name << "/)\n";
  return kOk;
}

}  // namespace phong
