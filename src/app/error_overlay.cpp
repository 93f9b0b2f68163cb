#include "app/error_overlay.h"

#include <imgui.h>

#include <string_view>

namespace phong {
namespace {

// format(d) split into its lines, each told by its place: the message, then the source line
// and the caret line when there is an excerpt.
void addLines(const Diagnostic& d, std::vector<ErrorLine>& out) {
  Diagnostic bare = d;
  bare.excerpt.clear();
  const std::string head = format(bare), all = format(d);
  const ErrorLine::Kind kind =
      d.severity == Severity::Error ? ErrorLine::Kind::Error : ErrorLine::Kind::Note;
  int excerptLine = 0;
  for (size_t from = 0; from < all.size();) {
    size_t end = all.find('\n', from);
    if (end == std::string::npos) end = all.size();
    ErrorLine line{kind, all.substr(from, end - from)};
    if (from >= head.size())
      line.kind = excerptLine++ == 0 ? ErrorLine::Kind::Source : ErrorLine::Kind::Caret;
    out.push_back(std::move(line));
    from = end + 1;
  }
}

ImVec4 colourOf(ErrorLine::Kind k) {
  switch (k) {
    case ErrorLine::Kind::Error:
      return {1.0f, 0.42f, 0.42f, 1.0f};  // light red
    case ErrorLine::Kind::Note:
      return {0.55f, 0.8f, 1.0f, 1.0f};  // light blue
    case ErrorLine::Kind::Source:
      return {0.92f, 0.92f, 0.92f, 1.0f};
    case ErrorLine::Kind::Caret:
      return {0.45f, 1.0f, 0.45f, 1.0f};  // green, as clang's
  }
  return {1, 1, 1, 1};
}

// `wrapAt`: the window's x where the text wraps; 0: it does not.
void showText(std::string_view text, const ImVec4& colour, float wrapAt) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  const bool wrap = wrapAt > 0.0f;
  if (wrap) ImGui::PushTextWrapPos(wrapAt);
  ImGui::TextUnformatted(text.data(), text.data() + text.size());
  if (wrap) ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
}

}  // namespace

std::vector<ErrorLine> errorLines(const Diagnostics& diags) {
  std::vector<ErrorLine> out;
  bool afterError = false;  // a note belongs to the message before it
  for (const Diagnostic& d : diags.items()) {
    if (d.severity == Severity::Error) afterError = true;
    if (d.severity == Severity::Warning) afterError = false;
    if (afterError) addLines(d, out);
  }
  return out;
}

void errorOverlay(const Diagnostics& diags, bool sceneShown, const char* next) {
  constexpr float kMargin = 4.0f, kPadding = 6.0f;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float width = vp->WorkSize.x - 2 * kMargin;
  // Over a scene, the box leaves most of it in view; over nothing it may take the window.
  const float most = (sceneShown ? 0.45f : 1.0f) * vp->WorkSize.y - 2 * kMargin;
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + kMargin, vp->WorkPos.y + vp->WorkSize.y - kMargin),
                          ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0.0f), ImVec2(width, most));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(kPadding, kPadding));
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
      ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_HorizontalScrollbar |
      ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  ImGui::Begin("##errors", nullptr, flags);
  const float wrapAt = width - kPadding - ImGui::GetStyle().ScrollbarSize;
  const size_t errors = diags.errorCount();
  ImGui::TextColored(ImVec4(0.75f, 0.75f, 0.75f, 1.0f), "%zu error%s: %s; %s", errors,
                     errors == 1 ? "" : "s",
                     sceneShown ? "showing the scene as it was" : "nothing to show", next);
  for (const ErrorLine& line : errorLines(diags)) {
    std::string_view text = line.text;
    if (line.kind == ErrorLine::Kind::Caret) {  // its margin as the source line's, the caret green
      const size_t bar = text.find("| ");
      const std::string_view margin = text.substr(0, bar == text.npos ? 0 : bar + 2);
      showText(margin, colourOf(ErrorLine::Kind::Source), 0.0f);
      ImGui::SameLine(0.0f, 0.0f);
      text.remove_prefix(margin.size());
    }
    // A message wraps before the box's edge and its scroll bar; a source line and its caret stay
    // as they are, aligned.
    const bool message = line.kind == ErrorLine::Kind::Error || line.kind == ErrorLine::Kind::Note;
    showText(text, colourOf(line.kind), message ? wrapAt : 0.0f);
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace phong
