#include "kinegen/view/page.hpp"

#include "kinegen/generator/emit_js.hpp"
#include "scene_json.hpp"

namespace kinegen::view {

const std::string& viewer_bundle();  // viewer_bundle.cpp, made at build time

namespace {

// Text inside <script> ends at "</script" and is confused by "<!--": both are
// written so the HTML parser passes over them ("<\/" reads as "</" in a JS string, a
// regular expression or a comment; JSON's "\u003c" is "<").
std::string script_safe(const std::string& text, bool json) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && json) {
      out += "\\u003c";
    } else if (text[i] == '<' && (text.compare(i, 2, "</") == 0 || text.compare(i, 4, "<!--") == 0)) {
      out += "<\\";
    } else {
      out += text[i];
    }
  }
  return out;
}

const char* kStyle = R"css(
html, body { margin: 0; height: 100%; font: 13px/1.4 system-ui, sans-serif; color: #1d2329; }
body { display: flex; }
#panel { width: 380px; min-width: 380px; height: 100%; overflow-y: auto; padding: 10px 14px; box-sizing: border-box;
         background: #fff; border-right: 1px solid #d5d9de; }
#scene { flex: 1; height: 100%; position: relative; }
h1 { font-size: 17px; margin: 4px 0; } h2 { font-size: 14px; margin: 14px 0 6px; border-bottom: 1px solid #e3e6ea; }
h3 { font-size: 13px; margin: 10px 0 4px; }
.source, .note { color: #5c6670; margin: 2px 0; }
.joint-row { display: grid; grid-template-columns: 90px 1fr 130px; gap: 6px; align-items: center; }
.joint-row .name { overflow: hidden; text-overflow: ellipsis; white-space: nowrap; }
.value { font-variant-numeric: tabular-nums; text-align: right; }
input[type=text] { width: 100%; box-sizing: border-box; font: inherit; margin: 2px 0; }
.toggle { display: block; } .message { color: #c0392b; min-height: 1em; }
table { border-collapse: collapse; width: 100%; font-size: 12px; }
th, td { border-bottom: 1px solid #eef0f2; padding: 1px 4px; text-align: left; white-space: nowrap; }
tr.hover td { background: #ffe8b3; } .scroll { overflow-x: auto; }
#solutions li { cursor: pointer; font-variant-numeric: tabular-nums; } #solutions li.selected { font-weight: bold; color: #2a8a2a; }
)css";

std::string arm_script(const ChainModel& model, const std::string& source_name) {
  return "(function () {\n" + gen::generate_js(model, source_name, gen::JsForm::Script) + "return { robot, frames };\n})()";
}

}  // namespace

bool page_available() { return !viewer_bundle().empty(); }

std::string page_html(const Scene& scene) {
  std::string arms = arm_script(scene.nominal, scene.source_name);
  if (scene.calibrated) arms += ",\n" + arm_script(*scene.calibrated, scene.source_name + " (calibrated)");
  std::string html = "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>kinegen view: " +
                     scene.nominal.name /* an identifier: nothing to escape */ + "</title>\n<style>" + kStyle +
                     "</style>\n</head>\n<body>\n" + "<div id=\"panel\"></div>\n<div id=\"scene\"></div>\n" +
                     "<script type=\"application/json\" id=\"kinegen-view-data\">" +
                     script_safe(scene_json(scene).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), true) +
                     "</script>\n<script>\nwindow.kinegenArms = [\n" + script_safe(arms, false) + "\n];\n</script>\n<script>\n" +
                     script_safe(viewer_bundle(), false) + "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace kinegen::view
