(function () {
  "use strict";
  var errors = [];
  window.addEventListener("error", function (e) { errors.push(String(e.message)); });
  function key(td) {
    var v = td.getAttribute("data-sort");
    var n = Number(v);
    return v !== null && v !== "" && !isNaN(n) ? n : String(v);
  }
  function sortBy(table, col, th) {
    var body = table.tBodies[0];
    var rows = Array.prototype.slice.call(body.rows);
    var asc = !th.classList.contains("asc");
    Array.prototype.forEach.call(th.parentNode.children, function (h) { h.classList.remove("asc", "desc"); });
    th.classList.add(asc ? "asc" : "desc");
    rows.sort(function (a, b) {
      var x = key(a.cells[col]), y = key(b.cells[col]);
      var c = (typeof x === "number" && typeof y === "number") ? x - y : String(x).localeCompare(String(y));
      return asc ? c : -c;
    });
    rows.forEach(function (r) { body.appendChild(r); });
  }
  var tables = document.querySelectorAll("table.sortable");
  Array.prototype.forEach.call(tables, function (t) {
    var heads = t.tHead ? t.tHead.rows[0].cells : [];
    Array.prototype.forEach.call(heads, function (th, i) {
      th.addEventListener("click", function () { sortBy(t, i, th); });
    });
  });
  // A link to a runs table opens it.
  function openTarget() {
    var id;
    try { id = decodeURIComponent(location.hash.slice(1)); } catch (e) { return; }
    var el = id && document.getElementById(id);
    if (el && el.tagName === "DETAILS") { el.open = true; }
  }
  window.addEventListener("hashchange", openTarget);
  openTarget();
  var data = JSON.parse(document.getElementById("locbench-data").textContent);
  window.locbench = {
    ready: true,
    scenarios: data.scenarios,
    localizers: data.localizers,
    runs: data.runs,
    missing: data.missing,
    charts: document.querySelectorAll(".chart svg").length,
    sortableTables: tables.length,
    replays: document.querySelectorAll("a[href$='replay.html']").length,
    errors: errors,
    resources: performance.getEntriesByType("resource").length,
    // Sorts a table by a column and returns the column's cells in that order; `restore`
    // puts the rows back as the page had them.
    sort: function (tableId, col, restore) {
      var t = document.getElementById(tableId);
      var before = Array.prototype.slice.call(t.tBodies[0].rows);
      sortBy(t, col, t.tHead.rows[0].cells[col]);
      var cells = Array.prototype.map.call(t.tBodies[0].rows, function (r) { return r.cells[col].getAttribute("data-sort"); });
      if (restore) {
        before.forEach(function (r) { t.tBodies[0].appendChild(r); });
        Array.prototype.forEach.call(t.tHead.rows[0].cells, function (h) { h.classList.remove("asc", "desc"); });
      }
      return cells;
    }
  };
  var state = document.getElementById("locbench-state");
  var s = {};
  ["ready", "scenarios", "localizers", "runs", "missing", "charts", "sortableTables", "replays", "errors", "resources"].forEach(function (k) { s[k] = window.locbench[k]; });
  // Sorting works: the success column ascending is in order (and the page is left as it was).
  var col = window.locbench.sort("scorecard", 3, true).map(Number);
  s.sortedBySuccess = col.length;
  s.sortOrdered = col.every(function (v, i) { return i === 0 || col[i - 1] <= v; });
  state.textContent = JSON.stringify(s);
})();
