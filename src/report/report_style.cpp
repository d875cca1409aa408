#include "report/report_style.hpp"

namespace cdrheo::report {

const std::string& page_css() {
  static const std::string css = R"(
body { font-family: sans-serif; max-width: 1400px; margin: 1em auto; padding: 0 1em; color: #222; line-height: 1.35; }
h1 { margin-bottom: 0.2em; }
section { border-top: 1px solid #bbb; margin-top: 1.5em; padding-top: 0.5em; page-break-inside: avoid; }
.run { display: flex; flex-wrap: wrap; gap: 1.5em; margin: 0.8em 0; }
.images { flex: 1 1 480px; max-width: 640px; }
.images img { width: 100%; border: 1px solid #ddd; }
img.bench { max-width: 640px; width: 100%; }
.text { flex: 1 1 420px; min-width: 0; }
.caption { background: #f4f4f4; padding: 0.4em 0.6em; }
.claim { background: #eef4fb; padding: 0.4em 0.6em; }
.prov, .note { color: #555; font-size: 0.9em; }
.missing { color: #a00; }
.warn { color: #8a5a00; background: #fff6e0; padding: 0.2em 0.4em; }
.badge { padding: 0.05em 0.45em; border-radius: 0.3em; font-size: 0.9em; white-space: nowrap; }
.badge.pass { background: #d8f0d8; color: #145214; }
.badge.fail { background: #f8d0d0; color: #800; }
.badge.neutral { background: #e8e8e8; color: #333; }
table.data { border-collapse: collapse; font-size: 0.85em; margin: 0.3em 0; }
table.data th, table.data td { border: 1px solid #ccc; padding: 0.15em 0.4em; text-align: left; white-space: nowrap; }
td.message { white-space: normal; }
.scroll { overflow-x: auto; }
details { margin: 0.3em 0; }
code { font-size: 0.9em; }
@page { size: A4; margin: 1.5cm; }
@media print { .images img { max-height: 9cm; width: auto; max-width: 100%; } }
)";
  return css;
}

const std::string& image_check_script() {
  static const std::string js = R"(
window.addEventListener('load', function () {
  var imgs = document.querySelectorAll('img'), broken = [];
  imgs.forEach(function (im) {
    var ok = im.complete && im.naturalWidth > 0;
    im.setAttribute('data-loaded', ok ? 'yes' : 'no');
    if (!ok) broken.push(im.getAttribute('src'));
  });
  document.body.setAttribute('data-images', String(imgs.length));
  document.body.setAttribute('data-images-broken', String(broken.length));
  var p = document.getElementById('image-check');
  if (broken.length) { p.className = 'warn'; p.textContent = broken.length + ' of ' + imgs.length + ' images did not load: ' + broken.join(', '); }
  else { p.textContent = 'All ' + imgs.length + ' images loaded.'; }
});
)";
  return js;
}

}  // namespace cdrheo::report
