#pragma once
// Sortable, filterable tables on every page the project writes, inline so a page works
// from file:// with no other file: a click on a header of a <table class="sortable">
// sorts its rows by that column (again: the other way), numbers by value and text
// alphabetically, and a box above the table keeps only the rows holding its text. The
// header row is the table's first row of <th> cells; cells without a value ("–", "-")
// sort last either way. A cell's data-sort attribute, when present, is its sort key.
namespace dvp::reports {

inline constexpr const char* kTableSortJs = R"js(
(function () {
  'use strict';
  function key(td) {
    var text = (td.dataset.sort !== undefined ? td.dataset.sort : td.textContent).trim();
    if (text === '' || text === '-' || text === '\u2013') return null;
    var n = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?/.exec(text.replace('\u2212', '-'));
    return n ? { num: parseFloat(n[0]), text: text } : { num: NaN, text: text };
  }
  function header(table) {
    for (var i = 0; i < table.rows.length; ++i) {
      var cells = table.rows[i].cells, all = cells.length > 0;
      for (var c = 0; c < cells.length; ++c) all = all && cells[c].tagName === 'TH';
      if (all) return table.rows[i];
    }
    return null;
  }
  function rowsAfter(table, head) {
    return Array.prototype.filter.call(table.rows, function (r) {
      return r.rowIndex > head.rowIndex && r.parentNode !== table.tHead && r.parentNode !== table.tFoot;
    });
  }
  function sort(table, head, col) {
    var th = head.cells[col];
    var up = th.getAttribute('aria-sort') !== 'ascending';
    for (var c = 0; c < head.cells.length; ++c) head.cells[c].removeAttribute('aria-sort');
    th.setAttribute('aria-sort', up ? 'ascending' : 'descending');
    var rows = rowsAfter(table, head);
    var keys = rows.map(function (r) { return r.cells[col] ? key(r.cells[col]) : null; });
    var numeric = keys.every(function (k) { return k === null || !isNaN(k.num); });
    var order = rows.map(function (r, i) { return i; });
    order.sort(function (a, b) {
      var ka = keys[a], kb = keys[b];
      if (ka === null || kb === null) return ka === kb ? a - b : (ka === null ? 1 : -1);
      var d = numeric ? ka.num - kb.num : ka.text.localeCompare(kb.text, undefined, { numeric: true });
      return d === 0 ? a - b : (up ? d : -d);
    });
    order.forEach(function (i) { rows[i].parentNode.appendChild(rows[i]); });
  }
  Array.prototype.forEach.call(document.querySelectorAll('table.sortable'), function (table) {
    var head = header(table);
    if (!head) return;
    Array.prototype.forEach.call(head.cells, function (th, col) {
      th.classList.add('sort');
      th.tabIndex = 0;
      th.title = 'sort by this column';
      th.addEventListener('click', function () { sort(table, head, col); });
      th.addEventListener('keydown', function (e) {
        if (e.key === 'Enter') { e.preventDefault(); sort(table, head, col); }
      });
    });
    var box = document.createElement('input');
    box.type = 'search';
    box.className = 'filter';
    box.placeholder = 'filter rows';
    box.setAttribute('aria-label', 'filter the rows of the table below');
    box.addEventListener('input', function () {
      var want = box.value.trim().toLowerCase();
      rowsAfter(table, head).forEach(function (r) {
        r.hidden = want !== '' && r.textContent.toLowerCase().indexOf(want) < 0;
      });
    });
    table.parentNode.insertBefore(box, table);
  });
})();
)js";

}  // namespace dvp::reports
