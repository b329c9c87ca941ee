#pragma once
// The baseline-against-actual comparison of a golden case that did not pass, inline so
// the page works from file:// with no other file: in a <div class="compare"> the actual
// image lies over the baseline; its slider either swipes (the actual right of the
// slider's position, the baseline left of it) or sets the actual's opacity (onion skin).
namespace dvp::reports {

inline constexpr const char* kImageCompareJs = R"js(
(function () {
  'use strict';
  Array.prototype.forEach.call(document.querySelectorAll('div.compare'), function (box) {
    var over = box.querySelector('img.over');
    var slider = box.querySelector('input[type=range]');
    var mode = box.querySelector('select');
    function apply() {
      var v = parseFloat(slider.value);
      if (mode.value === 'onion') {
        over.style.clipPath = 'none';
        over.style.opacity = String(v / 100);
      } else {
        over.style.opacity = '1';
        over.style.clipPath = 'inset(0 0 0 ' + v + '%)';
      }
    }
    slider.addEventListener('input', apply);
    mode.addEventListener('change', apply);
    apply();
  });
})();
)js";

}  // namespace dvp::reports
