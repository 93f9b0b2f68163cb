// phong view under a virtual display (Xvfb): opens, draws, saves a screenshot, exits; shows a
// scene's errors in the window until its files are fixed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "gpu/pixels.h"
#include "support.h"

namespace fs = std::filesystem;
using phong::test::TempDir;

namespace {

fs::path tempPng(const char* name) {
  return fs::temp_directory_path() / (std::string("phong_view_") + std::to_string(getpid()) + name);
}

// The X11 GL driver is unloaded before exit, so LeakSanitizer cannot tell its allocations from
// ours: leak checks stay on for every other test, off for these processes.
const std::string kXvfb =
    "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "
    "xvfb-run -a -s '-screen 0 1280x1024x24' ";

// `sm` with an unknown keyword in place of the sky's SCALE.
std::string broken(const std::string& sm) {
  return phong::test::replacedOnce(sm, "SCALE 10.0", "SCALLE 10.0");
}

// Written, with its modification time a second on (an editor's save on a coarse clock).
void save(const fs::path& p, const std::string& text) {
  phong::test::writeFile(p, text);
  fs::last_write_time(p, fs::last_write_time(p) + std::chrono::seconds(1));
}

// `phong view` running in the background under Xvfb, in `dir`, its output in a file.
class Viewer {
 public:
  Viewer(const TempDir& dir, const std::string& args) : dir_(dir.path()) {
    // exec: the pid written is the viewer's own, for the signal that closes it.
    phong::test::writeFile(
        dir_ / "run.sh",
        "echo $$ > pid\necho \"$DISPLAY\" > display\necho \"$XAUTHORITY\" > xauthority\nexec " +
            phong::test::shellQuote(PHONG_BINARY) + " view " + args + "\n");
    const std::string q = phong::test::shellQuote(dir_.string());
    const std::string command =
        "cd " + q + " && (" + kXvfb + "sh run.sh > log 2>&1; echo $? > rc) &";
    if (std::system(command.c_str()) != 0) ADD_FAILURE() << "cannot start: " << command;
  }
  ~Viewer() {
    if (!exited()) {
      if (const int pid = this->pid(); pid > 0) kill(pid, SIGKILL);
      waitUntil([&] { return exited(); });
    }
  }

  std::string output() const { return phong::test::readFile(dir_ / "log"); }
  // One line of the output holding every one of `words`.
  bool outputLineHas(const std::vector<std::string>& words) const {
    phong::test::CommandResult r;
    r.output = output();
    return r.lineHas(words);
  }
  bool exited() const { return fs::exists(dir_ / "rc"); }

  // Whether the output came to hold `text` in time (generous: a slow machine under ASan).
  bool waitFor(const std::string& text) {
    return waitUntil([&] { return output().find(text) != std::string::npos || exited(); }) &&
           output().find(text) != std::string::npos;
  }

  // Whether the output came to hold `text` `times` times.
  bool waitFor(const std::string& text, int times) {
    auto count = [&] {
      const std::string out = output();
      int n = 0;
      for (size_t at = out.find(text); at != std::string::npos; at = out.find(text, at + 1)) ++n;
      return n;
    };
    return waitUntil([&] { return count() >= times || exited(); }) && count() >= times;
  }

  // Runs xdotool on the viewer's display with `commands`, %w standing for its window.
  bool xdotool(const std::string& commands) const {
    std::string c = commands;
    for (size_t at = c.find("%w"); at != std::string::npos; at = c.find("%w"))
      c.replace(at, 2, "$w");
    const std::string display = trimmed(phong::test::readFile(dir_ / "display")),
                      auth = trimmed(phong::test::readFile(dir_ / "xauthority"));
    return std::system(("export DISPLAY=" + phong::test::shellQuote(display) +
                        " XAUTHORITY=" + phong::test::shellQuote(auth) +
                        "; w=$(xdotool search --name '^phong' | head -n 1) && [ -n \"$w\" ] && "
                        "xdotool windowfocus $w " +
                        c)
                           .c_str()) == 0;
  }

  // Closes the window as Esc does (the last frame saved by --screenshot); the exit status.
  int close() {
    const int pid = this->pid();
    if (pid <= 0) return -1;
    kill(pid, SIGTERM);
    if (!waitUntil([&] { return exited() && !phong::test::readFile(dir_ / "rc").empty(); }))
      return -1;
    return std::atoi(phong::test::readFile(dir_ / "rc").c_str());
  }

 private:
  int pid() const { return std::atoi(phong::test::readFile(dir_ / "pid").c_str()); }
  static std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
  }

  template <class Done>
  static bool waitUntil(Done done) {
    for (int i = 0; i < 3000; ++i) {  // 150 s
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  fs::path dir_;
};

phong::Pixels readShot(const fs::path& path) {
  std::string error;
  phong::Pixels px = phong::readPng(path, error);
  EXPECT_TRUE(error.empty()) << error;
  return px;
}

// Pixels in rows [y0, y1) of the error box's light red (the text of an "error:" line).
int errorRedPixels(const phong::Pixels& px, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < px.width; ++x) {
      const uint8_t* p = px.at(x, y);
      n += p[0] >= 240 && p[1] >= 90 && p[1] <= 125 && p[2] >= 90 && p[2] <= 125;
    }
  return n;
}

// Pixels in rows [y0, y1) more than 12 away (in some channel) from the viewer's clear colour.
int notClearPixels(const phong::Pixels& px, int y0, int y1) {
  const int clear[3] = {26, 31, 41};  // kClearColour, 0.1 0.12 0.16
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < px.width; ++x) {
      const uint8_t* p = px.at(x, y);
      bool differs = false;
      for (int c = 0; c < 3; ++c) differs |= std::abs(p[c] - clear[c]) > 12;
      n += differs;
    }
  return n;
}

// The box runs along the bottom of the window: its rows, and the rows at the top it leaves.
constexpr int kBoxRows = 70, kTopRows = 200;

}  // namespace

TEST(View, OpensDrawsSavesAScreenshotAndExits) {
  const fs::path shot = tempPng("_shot.png");
  // The X11 GL driver is unloaded before exit, so LeakSanitizer cannot tell its allocations
  // from ours: leak checks stay on for every other test, off for this one process.
  phong::test::CommandResult r = phong::test::runCommand(
      "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "
      "xvfb-run -a -s '-screen 0 1280x1024x24' " +
      std::string(PHONG_BINARY) + " view --exit-after 5 --show-lights --screenshot " +
      shot.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::string error;
  phong::Pixels px = phong::readPng(shot, error);
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_EQ(px.width, 960);
  EXPECT_EQ(px.height, 720);
  // A real frame: the objects and the ground differ from the clear colour at the top.
  const uint8_t* sky = px.at(px.width / 2, 2);
  const uint8_t* ground = px.at(px.width / 2, px.height - 2);
  EXPECT_NE(std::vector<uint8_t>(sky, sky + 3), std::vector<uint8_t>(ground, ground + 3));
  fs::remove(shot);
}

TEST(View, WithoutADisplayPointsToRender) {
  phong::test::CommandResult r = phong::test::runCommand(
      "env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(PHONG_BINARY) + " view --exit-after 1");
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("phong render"), std::string::npos) << r.output;
}

// --panel opens the light and material panel over the top-left corner of the frame.
TEST(View, PanelDrawsOverTheTopLeftCorner) {
  auto shoot = [](const std::string& flags, const fs::path& shot) {
    phong::test::CommandResult r = phong::test::runCommand(
        "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "
        "xvfb-run -a -s '-screen 0 1280x1024x24' " +
        std::string(PHONG_BINARY) + " view --exit-after 5 " + flags + " --screenshot " +
        shot.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("no panel"), std::string::npos) << r.output;
    std::string error;
    phong::Pixels px = phong::readPng(shot, error);
    EXPECT_TRUE(error.empty()) << error;
    fs::remove(shot);
    return px;
  };
  const phong::Pixels plain = shoot("", tempPng("_plain.png"));
  const phong::Pixels panel = shoot("--panel", tempPng("_panel.png"));
  ASSERT_EQ(plain.width, 960);
  ASSERT_EQ(panel.width, 960);
  ASSERT_EQ(plain.height, panel.height);
  // The corner shows only the sky without the panel, so nothing there moves between the runs.
  int differing = 0, total = 0;
  for (int y = 20; y < 120; ++y)
    for (int x = 20; x < 300; ++x, ++total) {
      const uint8_t* a = plain.at(x, y);
      const uint8_t* b = panel.at(x, y);
      int most = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = a[c] > b[c] ? a[c] - b[c] : b[c] - a[c];
        if (d > most) most = d;
      }
      differing += most > 24;
    }
  EXPECT_GT(differing, total / 2) << differing << " of " << total << " corner pixels differ";
  // The far corner shows the scene in both.
  const uint8_t* a = plain.at(plain.width - 4, 4);
  const uint8_t* b = panel.at(panel.width - 4, 4);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 8) << "channel " << c;
}

// A scene that does not load opens the window all the same, with its errors over a cleared frame.
TEST(View, ABrokenSceneShowsItsErrors) {
  TempDir dir;
  phong::test::writeFile(dir / "SM.txt", broken(phong::test::copyDefaultScene(dir.path())));
  const fs::path shot = dir / "shot.png";
  phong::test::CommandResult r = phong::test::runCommand(
      "cd " + phong::test::shellQuote(dir.path().string()) + " && " + kXvfb +
      std::string(PHONG_BINARY) + " view SM.txt --exit-after 5 --screenshot " + shot.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(r.lineHas({"SM.txt:", "error:", "SCALLE"})) << r.output;  // the terminal too
  EXPECT_TRUE(r.has("waiting for a file to change")) << r.output;
  const phong::Pixels px = readShot(shot);
  ASSERT_EQ(px.height, 720);
  EXPECT_GT(errorRedPixels(px, px.height - kBoxRows, px.height), 200);
  EXPECT_GT(notClearPixels(px, px.height - kBoxRows, px.height), px.width * kBoxRows / 2);
  // Above the box: the cleared frame, and no text.
  EXPECT_EQ(notClearPixels(px, 0, kTopRows), 0);
}

// Fixing the file clears the errors and shows the scene.
TEST(View, AFixClearsTheErrors) {
  TempDir dir;
  const std::string sm = phong::test::copyDefaultScene(dir.path());
  save(dir / "SM.txt", broken(sm));
  Viewer viewer(dir, "SM.txt --screenshot shot.png");
  ASSERT_TRUE(viewer.waitFor("waiting for a file to change")) << viewer.output();
  save(dir / "SM.txt", sm);
  ASSERT_TRUE(viewer.waitFor("no errors now")) << viewer.output();
  ASSERT_EQ(viewer.close(), 0) << viewer.output();
  const phong::Pixels px = readShot(dir / "shot.png");
  ASSERT_EQ(px.height, 720) << viewer.output();
  EXPECT_LT(errorRedPixels(px, px.height - kBoxRows, px.height), 20);
  EXPECT_GT(notClearPixels(px, 0, kTopRows), px.width * kTopRows / 2);  // the sky
}

// A reload that fails keeps drawing the scene as it was, with the errors over it.
TEST(View, AFailedReloadShowsItsErrorsOverTheScene) {
  TempDir dir;
  const std::string sm = phong::test::copyDefaultScene(dir.path());
  Viewer viewer(dir, "SM.txt --screenshot shot.png");
  ASSERT_TRUE(viewer.waitFor("Esc quit")) << viewer.output();  // in the frame loop
  save(dir / "SM.txt", broken(sm));
  ASSERT_TRUE(viewer.waitFor("still showing the scene as it was")) << viewer.output();
  ASSERT_EQ(viewer.close(), 0) << viewer.output();
  EXPECT_TRUE(viewer.outputLineHas({"SM.txt:", "error:", "SCALLE"})) << viewer.output();
  const phong::Pixels px = readShot(dir / "shot.png");
  ASSERT_EQ(px.height, 720) << viewer.output();
  EXPECT_GT(errorRedPixels(px, px.height - kBoxRows, px.height), 200);
  EXPECT_GT(notClearPixels(px, 0, kTopRows), px.width * kTopRows / 2);  // the sky
}

TEST(View, ABrokenSceneWithoutADisplayIsBadInput) {
  TempDir dir;
  phong::test::writeFile(dir / "SM.txt", broken(phong::test::copyDefaultScene(dir.path())));
  phong::test::CommandResult r =
      phong::test::runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(PHONG_BINARY) +
                              " view " + (dir / "SM.txt").string() + " --exit-after 1");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_TRUE(r.lineHas({"SM.txt:", "error:", "SCALLE"})) << r.output;
}

// The panel's edit saved with Ctrl+S changes exactly its line; undone and saved again, the file
// is as it was, byte for byte.
TEST(View, SaveWritesThePanelsEditAndUndoTakesItBack) {
  TempDir dir;
  const std::string sm = phong::test::copyDefaultScene(dir.path());
  Viewer viewer(dir, "SM.txt --panel");
  ASSERT_TRUE(viewer.waitFor("Esc quit")) << viewer.output();
  // A click on the AMBIENT WEIGHT slider (the panel's fifth row) sets it where it lands.
  ASSERT_TRUE(viewer.xdotool("mousemove --window %w 190 136 click 1 sleep 0.5 key ctrl+s"));
  ASSERT_TRUE(viewer.waitFor("phong view: saved SM.txt")) << viewer.output();
  const std::string saved = phong::test::readFile(dir / "SM.txt");
  const size_t at = sm.find("AMBIENTWEIGHT 0.2\n");
  ASSERT_NE(at, std::string::npos);
  const size_t end = saved.find('\n', at);
  ASSERT_NE(end, std::string::npos) << saved;
  EXPECT_EQ(saved.substr(0, at), sm.substr(0, at));
  EXPECT_EQ(saved.substr(end), sm.substr(at + std::string("AMBIENTWEIGHT 0.2").size()));
  const std::string line = saved.substr(at, end - at);
  EXPECT_NE(line, "AMBIENTWEIGHT 0.2");
  EXPECT_EQ(line.rfind("AMBIENTWEIGHT 0.", 0), 0u) << line;
  // The watcher reads the saved file again; then undo, and save.
  ASSERT_TRUE(viewer.waitFor("reloading")) << viewer.output();
  ASSERT_TRUE(viewer.xdotool("sleep 0.5 key ctrl+z sleep 0.5 key ctrl+s"));
  ASSERT_TRUE(viewer.waitFor("phong view: saved SM.txt", 2)) << viewer.output();
  EXPECT_EQ(phong::test::readFile(dir / "SM.txt"), sm);
  EXPECT_EQ(viewer.close(), 0) << viewer.output();
}

// --set in the window, then Ctrl+S: the file gets the edits.
TEST(View, SaveWritesTheSetEdits) {
  TempDir dir;
  const std::string sm = phong::test::copyDefaultScene(dir.path());
  Viewer viewer(dir, "SM.txt --set light.1.COLOR=1,0.5,0");
  ASSERT_TRUE(viewer.waitFor("Esc quit")) << viewer.output();
  ASSERT_TRUE(viewer.xdotool("key ctrl+s"));
  ASSERT_TRUE(viewer.waitFor("phong view: saved SM.txt")) << viewer.output();
  EXPECT_EQ(phong::test::readFile(dir / "SM.txt"),
            phong::test::replacedOnce(sm, "COLOR 0.2, 0.4, 1.0", "COLOR 1, 0.5, 0"));
  EXPECT_EQ(viewer.close(), 0) << viewer.output();
}

// A course folder's EM.txt under the course's keys: F1 no effect, F2 BW, F3 Blur, F4 Bloom; F12
// saves the window's frame, grey under BW.
TEST(View, FKeysShowACourseFoldersEffects) {
  REQUIRE_CORPUS("Nhan1989__SimpleOpenGLESFramework");
  const fs::path entry = fs::path(PHONG_CORPUS_DIR) / "Nhan1989__SimpleOpenGLESFramework";
  TempDir dir;
  Viewer viewer(dir, phong::test::shellQuote((entry / "Resources/SM.txt").string()) + " --rm " +
                         phong::test::shellQuote((entry / "Resources/RM.txt").string()));
  ASSERT_TRUE(viewer.waitFor("Esc quit")) << viewer.output();
  ASSERT_TRUE(viewer.xdotool("key F2 sleep 0.5 key F12"));
  ASSERT_TRUE(viewer.waitFor("phong view: effect BW, 1 pass")) << viewer.output();
  ASSERT_TRUE(viewer.waitFor("phong view: saved phong_")) << viewer.output();
  ASSERT_TRUE(viewer.xdotool("sleep 0.5 key F3"));
  ASSERT_TRUE(viewer.waitFor("phong view: effect Blur, 1 pass")) << viewer.output();
  ASSERT_TRUE(viewer.xdotool("sleep 0.5 key F4"));
  ASSERT_TRUE(viewer.waitFor("phong view: effect Bloom, 7 passes")) << viewer.output();
  ASSERT_TRUE(viewer.xdotool("sleep 0.5 key F1"));
  ASSERT_TRUE(viewer.waitFor("phong view: no effect")) << viewer.output();
  EXPECT_EQ(viewer.close(), 0) << viewer.output();
  std::optional<fs::path> shot;
  for (const fs::directory_entry& e : fs::directory_iterator(dir.path()))
    if (e.path().extension() == ".png") shot = e.path();
  ASSERT_TRUE(shot) << viewer.output();
  const phong::Pixels px = readShot(*shot);
  ASSERT_GT(px.width, 0);
  int coloured = 0;
  for (int y = 0; y < px.height; ++y)
    for (int x = 0; x < px.width; ++x) {
      const uint8_t* p = px.at(x, y);
      coloured += std::abs(p[0] - p[1]) + std::abs(p[1] - p[2]) > 3;
    }
  EXPECT_EQ(coloured, 0) << "the frame under BW is not grey";
}

namespace {

// The mean of r + g + b over the pixels `mask` marks.
double meanIn(const phong::Pixels& px, const std::vector<bool>& mask) {
  double sum = 0;
  long n = 0;
  for (int y = 0; y < px.height; ++y)
    for (int x = 0; x < px.width; ++x)
      if (mask[static_cast<size_t>(y) * px.width + x]) {
        const uint8_t* p = px.at(x, y);
        sum += p[0] + p[1] + p[2];
        ++n;
      }
  return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace

// The sun's shadows in the window: where a headless render puts them, the window darkens as much.
TEST(View, DrawsTheShadowsARenderDraws) {
  const std::string scene = std::string(PHONG_SOURCE_DIR) + "/scenes/tarea10/SM.txt";
  const std::string on = " --set light.0.SHADOW=ON";
  std::string error;
  phong::Pixels frames[2][2];  // [window, render][without, with]
  for (int shadowed = 0; shadowed < 2; ++shadowed) {
    const fs::path shot = tempPng(shadowed ? "_on.png" : "_off.png");
    const fs::path still = tempPng(shadowed ? "_ron.png" : "_roff.png");
    const std::string set = shadowed ? on : "";
    phong::test::CommandResult r = phong::test::runCommand(
        kXvfb + PHONG_BINARY + " view " + scene + set + " --exit-after 3 --screenshot " +
        shot.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = phong::test::runCommand(std::string(PHONG_BINARY) + " render " + scene + set + " -o " +
                                still.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    frames[0][shadowed] = phong::readPng(shot, error);
    ASSERT_TRUE(error.empty()) << error;
    frames[1][shadowed] = phong::readPng(still, error);
    ASSERT_TRUE(error.empty()) << error;
    fs::remove(shot);
    fs::remove(still);
  }
  const phong::Pixels& off = frames[1][0];
  const phong::Pixels& with = frames[1][1];
  ASSERT_EQ(frames[0][1].width, off.width);
  ASSERT_EQ(frames[0][1].height, off.height);
  // Where the render's shadows fall: pixels the sun's shadow darkens by more than 60 of 765.
  std::vector<bool> shadow(static_cast<size_t>(off.width) * off.height, false);
  long marked = 0;
  for (int y = 0; y < off.height; ++y)
    for (int x = 0; x < off.width; ++x) {
      const uint8_t *a = off.at(x, y), *b = with.at(x, y);
      if ((a[0] + a[1] + a[2]) - (b[0] + b[1] + b[2]) > 60) {
        shadow[static_cast<size_t>(y) * off.width + x] = true;
        ++marked;
      }
    }
  ASSERT_GT(marked, 5000) << "the render should show the sun's shadows";
  const double rendered = meanIn(off, shadow) - meanIn(with, shadow);
  const double window = meanIn(frames[0][0], shadow) - meanIn(frames[0][1], shadow);
  EXPECT_NEAR(window, rendered, 0.1 * rendered)
      << "the window darkens the shadows by " << window << ", the render by " << rendered;
}
