#pragma once
// The step scrubber of a use-case page, inline so the page works from
// file:// with no other file: a slider over every step (plus play/pause and the arrow
// keys) seeks every <video class="scrub"> to the middle of that step's frame, fills
// the step table from the page's <script id="step-data" type="application/json"> and
// moves the cursor of every plot (<figure class="plot" data-x0 data-x1 data-left
// data-width>: its time range and, in percent of the picture, its data window) to the
// step's time. Over a plot the pointer's time and step show, with each series' value
// there (the figure's data-values: [[label, [value per step]], ...]); a click moves the
// slider there.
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
  var plots = Array.prototype.slice.call(document.querySelectorAll('figure.plot[data-x0]')).map(function (f) {
    return { fig: f, x0: parseFloat(f.dataset.x0), x1: parseFloat(f.dataset.x1),
             left: parseFloat(f.dataset.left), width: parseFloat(f.dataset.width),
             values: JSON.parse(f.dataset.values || '[]'),
             cursor: f.querySelector('.cursor'), hover: f.querySelector('.hover') };
  });
  function at(p, t) { return p.left + (t - p.x0) / (p.x1 - p.x0) * p.width; }
  function cursors(k) {
    var t = data.steps[k][0];
    plots.forEach(function (p) {
      var x = at(p, t);
      p.cursor.hidden = x < p.left || x > p.left + p.width;
      p.cursor.style.left = x.toFixed(3) + '%';
    });
  }
  // The step nearest the pointer's time, or -1 outside the plot's data window.
  function stepAt(p, e) {
    var r = p.fig.getBoundingClientRect();
    var pct = (e.clientX - r.left) / r.width * 100;
    if (pct < p.left || pct > p.left + p.width) return -1;
    var t = p.x0 + (pct - p.left) / p.width * (p.x1 - p.x0), best = 0;
    for (var i = 1; i <= last; ++i) {
      if (Math.abs(data.steps[i][0] - t) < Math.abs(data.steps[best][0] - t)) best = i;
    }
    return best;
  }
  plots.forEach(function (p) {
    p.fig.addEventListener('mousemove', function (e) {
      var k = stepAt(p, e);
      if (k < 0) { p.hover.textContent = ''; return; }
      var text = 't = ' + data.steps[k][0].toFixed(2) + ' s, step ' + k;
      p.values.forEach(function (s) {
        var v = s[1][k];
        text += '\n' + s[0] + ': ' + (v === null || v === undefined ? '\u2013' : String(v));
      });
      p.hover.textContent = text;
    });
    p.fig.addEventListener('mouseleave', function () { p.hover.textContent = ''; });
    p.fig.addEventListener('click', function (e) {
      var k = stepAt(p, e);
      if (k >= 0) { stop(); show(k, true); }
    });
  });
  function show(k, seek) {
    k = Math.max(0, Math.min(last, k | 0));
    slider.value = String(k);
    label.textContent = 'step ' + k + ' of ' + last + ', t = ' + data.steps[k][0].toFixed(2) + ' s';
    table(k);
    cursors(k);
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
