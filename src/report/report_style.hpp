#pragma once
// Static parts of the report page: its style sheet and the script that, once
// the page has loaded, checks every image (naturalWidth > 0), marks each with
// data-loaded="yes"/"no", records the counts on <body> (data-images,
// data-images-broken) and says so at the top of the page. The headless
// Chromium test reads those marks from the DOM.
#include <string>

namespace cdrheo::report {

const std::string& page_css();
const std::string& image_check_script();

}  // namespace cdrheo::report
