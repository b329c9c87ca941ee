#pragma once
// The step scrubber of a use-case page, inline so the page works from
// file:// with no other file: a slider over every step (plus play/pause and the arrow
// keys) seeks every <video class="scrub"> to the middle of that step's frame and fills
// the step table from the page's <script id="step-data" type="application/json">.
namespace dvp::reports {

inline constexpr const char* kScrubberJs = R"js(
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('step-data').textContent);
  var slider = document.getElementById('scrub');
  var label = document.getElementById('scrub-label');
  var play = document.getElementById('scrub-play');
  var body = document.querySelector('#step-table tbody');
  var videos = Array.prototype.slice.call(document.querySelectorAll('video.scrub'));
  var fps = parseFloat(slider.dataset.fps);
  var last = data.steps.length - 1;
  var timer = null;
  function fmt(v, d) { return v === null ? '\u2013' : v.toFixed(d); }
  function cell(tr, text, cls) {
    var td = document.createElement('td');
    td.textContent = text;
    if (cls) td.className = cls;
    tr.appendChild(td);
  }
  function table(k) {
    var rows = data.steps[k][1];
    body.textContent = '';
    for (var i = 0; i < rows.length; ++i) {
      var r = rows[i], tr = document.createElement('tr'), mev = data.mev[i] === 1;
      cell(tr, data.ids[i]);
      cell(tr, fmt(r[0], 2), 'num'); cell(tr, fmt(r[1], 2), 'num');
      cell(tr, fmt(r[2], 2), 'num'); cell(tr, fmt(r[3], 2), 'num');
      cell(tr, r[4] === null ? '\u2013' : String(r[4]), 'num');
      cell(tr, r[5] === null ? '\u2013' : String(r[5]), 'num');
      cell(tr, fmt(r[6], 2), 'num');
      cell(tr, mev ? (r[7] ? 'yes' : 'no') : '\u2013', mev && !r[7] ? 'differs' : '');
      cell(tr, r[8] ? 'yes' : 'no', r[8] ? 'fail' : '');
      body.appendChild(tr);
    }
  }
  function show(k, seek) {
    k = Math.max(0, Math.min(last, k | 0));
    slider.value = String(k);
    label.textContent = 'step ' + k + ' of ' + last + ', t = ' + data.steps[k][0].toFixed(2) + ' s';
    table(k);
    if (seek) videos.forEach(function (v) { v.currentTime = (k + 0.5) / fps; });
  }
  function stop() { if (timer !== null) { clearInterval(timer); timer = null; play.textContent = 'play'; } }
  slider.addEventListener('input', function () { stop(); show(parseInt(slider.value, 10), true); });
  play.addEventListener('click', function () {
    if (timer !== null) { stop(); return; }
    if (parseInt(slider.value, 10) >= last) show(0, true);
    play.textContent = 'pause';
    timer = setInterval(function () {
      var k = parseInt(slider.value, 10) + 1;
      if (k > last) { stop(); return; }
      show(k, true);
    }, 1000 / fps);
  });
  document.addEventListener('keydown', function (e) {
    // On the slider itself the browser moves it (and fires 'input').
    if (e.target === slider && e.key !== ' ') return;
    if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
      e.preventDefault();
      stop();
      show(parseInt(slider.value, 10) + (e.key === 'ArrowRight' ? 1 : -1), true);
    } else if (e.key === ' ' && e.target === slider) {
      e.preventDefault();
      play.click();
    }
  });
  // A video played through its own controls moves the slider and the table with it.
  videos.forEach(function (v) {
    v.addEventListener('timeupdate', function () {
      if (timer === null && !v.paused) show(Math.floor(v.currentTime * fps), false);
    });
  });
  show(0, false);
})();
)js";

}  // namespace dvp::reports
