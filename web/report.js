// The HTML report's own script (src/tirewear/jobs/report.h, docs/report.md): builds one
// Vega-Lite specification per plot element (a div of class tw-plot; its data-plot attribute
// names the plot) from the page's data
// (<script type="application/json" id="tw-data">, written by the report generator) and draws
// it as SVG with vega-embed. When every plot is drawn, document.body.dataset.rendered is their
// count; on a failure console.error and document.body.dataset.renderError say why.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("tw-data").textContent);
  var WIDTH = 560;
  var TIRE_WIDTH = 440;  // two per row (profile, depth map) at a laptop's width
  // Axis labels of an ordinal axis of n values: every k-th, about 12 in all.
  function sparseLabels(n) {
    var k = Math.max(1, Math.ceil(n / 12));
    return {labelAngle: 0, labelExpr: k > 1 ? "datum.value % " + k + " === 0 ? datum.label : ''"
                                             : "datum.label"};
  }
  var HEIGHT = 220;
  // A print-safe look: dark text, light grid, colour-blind-safe categorical colours, and
  // sequential scales (viridis, blues) that stay ordered in grey.
  var CONFIG = {
    font: "Helvetica, Arial, sans-serif",
    background: "white",
    axis: {labelFontSize: 11, titleFontSize: 12, gridColor: "#dddddd", labelColor: "#222222",
           titleColor: "#222222", domainColor: "#555555", tickColor: "#555555"},
    legend: {labelFontSize: 11, titleFontSize: 12, labelLimit: 260},
    title: {fontSize: 13},
    view: {stroke: "#bbbbbb"},
    range: {category: {scheme: "tableau10"}}
  };

  function withUnit(label, unit) {
    return unit ? label + " [" + unit + "]" : label;
  }

  function base(extra) {
    var spec = {
      $schema: "https://vega.github.io/schema/vega-lite/v5.json",
      config: CONFIG
    };
    Object.keys(extra).forEach(function (k) { spec[k] = extra[k]; });
    return spec;
  }

  var specs = {};

  // Per tire: the lateral wear profile and the strip x sector depth map.
  (data.tires || []).forEach(function (t) {
    var profile = t.y_mm.map(function (y, i) { return {y_mm: y, depth: t.worn_depth_mm[i]}; });
    specs["profile-" + t.id] = base({
      width: TIRE_WIDTH, height: HEIGHT,
      data: {values: profile},
      mark: {type: "line", point: true, color: "#1f4e79"},
      encoding: {
        x: {field: "y_mm", type: "quantitative", title: "lateral position y [mm] (left +)"},
        y: {field: "depth", type: "quantitative", title: "worn depth (mean over sectors) [mm]"},
        tooltip: [{field: "y_mm", title: "y [mm]"}, {field: "depth", title: "depth [mm]"}]
      }
    });
    var cells = [];
    t.sector_depth_mm.forEach(function (row, strip) {
      row.forEach(function (d, sector) {
        cells.push({strip: strip, sector: sector, y_mm: t.y_mm[strip], depth: d});
      });
    });
    var nsectors = t.sector_depth_mm.length ? t.sector_depth_mm[0].length : 0;
    var dmin = Infinity, dmax = -Infinity;
    cells.forEach(function (c) { dmin = Math.min(dmin, c.depth); dmax = Math.max(dmax, c.depth); });
    var depthScale = {scheme: "viridis", reverse: true};
    // A uniform map (a whole-patch wear law wears every cell alike): the scale from 0 to it,
    // so that the legend reads its value rather than a degenerate range.
    if (cells.length && !(dmax > dmin)) depthScale.domain = [Math.min(0, dmin), dmax > 0 ? dmax : 1];
    specs["depthmap-" + t.id] = base({
      width: TIRE_WIDTH, height: HEIGHT,
      data: {values: cells},
      mark: {type: "rect"},
      encoding: {
        x: {field: "sector", type: "ordinal", title: "sector (around the circumference)",
            axis: sparseLabels(nsectors)},
        y: {field: "strip", type: "ordinal", title: "strip (across the tread)", sort: "descending",
            axis: sparseLabels(t.y_mm.length)},
        color: {field: "depth", type: "quantitative", title: "worn depth [mm]",
                scale: depthScale},
        tooltip: [{field: "strip"}, {field: "sector"}, {field: "y_mm", title: "y [mm]"},
                  {field: "depth", title: "depth [mm]"}]
      }
    });
  });

  // The vehicle: each tire's mass loss at its place on a plan view (front at the top).
  if (data.tires && data.tires.length > 1) {
    var axles = Math.max.apply(null, data.tires.map(function (t) { return t.axle; }));
    var wheels = data.tires.map(function (t) {
      return {name: t.name, x: t.side, y: t.axle, mass: t.mass_loss_g,
              label: t.name + ": " + t.mass_loss_g.toPrecision(4) + " g"};
    });
    var scaleX = {domain: [-1.8, 1.8]};
    var scaleY = {domain: [axles + 0.7, 0.3]};
    specs.vehicle = base({
      width: 360, height: Math.max(200, 110 * axles),
      layer: [
        {data: {values: [{x0: -0.75, x1: 0.75, y0: 0.55, y1: axles + 0.45}]},
         mark: {type: "rect", fill: "#f2f2f2", stroke: "#777777", cornerRadius: 12},
         encoding: {x: {field: "x0", type: "quantitative", scale: scaleX, axis: null},
                    x2: {field: "x1"},
                    y: {field: "y0", type: "quantitative", scale: scaleY, axis: null},
                    y2: {field: "y1"}}},
        {data: {values: [{x: 0, y: 0.45, text: "front"}]},
         mark: {type: "text", fontSize: 11, color: "#555555"},
         encoding: {x: {field: "x", type: "quantitative", scale: scaleX, axis: null},
                    y: {field: "y", type: "quantitative", scale: scaleY, axis: null},
                    text: {field: "text"}}},
        {data: {values: wheels},
         mark: {type: "square", size: 900, stroke: "#222222", strokeWidth: 1},
         encoding: {x: {field: "x", type: "quantitative", scale: scaleX, axis: null},
                    y: {field: "y", type: "quantitative", scale: scaleY, axis: null},
                    color: {field: "mass", type: "quantitative", title: "mass loss [g]",
                            scale: {scheme: "blues", zero: true}},
                    tooltip: [{field: "name", title: "tire"},
                              {field: "mass", title: "mass loss [g]"}]}},
        {data: {values: wheels},
         mark: {type: "text", dy: 28, fontSize: 11, color: "#222222"},
         encoding: {x: {field: "x", type: "quantitative", scale: scaleX, axis: null},
                    y: {field: "y", type: "quantitative", scale: scaleY, axis: null},
                    text: {field: "label"}}}
      ],
      resolve: {scale: {color: "independent"}}
    });
  }

  // Time series: one plot per group, one panel per unit, the phases shaded and named.
  var phases = data.phases || [];
  var tmax = phases.length ? phases[phases.length - 1].t1 : 0;
  var hours = tmax > 7200;
  var tdiv = hours ? 3600 : 1;
  var ttitle = hours ? "time [h]" : "time [s]";
  var phaseRows = phases.map(function (p, i) {
    return {name: p.name, t0: p.t0 / tdiv, t1: p.t1 / tdiv, odd: i % 2};
  });
  function phaseLayers() {
    if (!phaseRows.length || phaseRows.length > 60) return [];
    var layers = [{
      data: {values: phaseRows},
      mark: {type: "rect", opacity: 0.35},
      encoding: {x: {field: "t0", type: "quantitative"}, x2: {field: "t1"},
                 color: {field: "odd", type: "nominal", legend: null,
                         scale: {domain: [0, 1], range: ["#e8e8e8", "#cfd8e3"]}},
                 tooltip: [{field: "name", title: "phase"}]}
    }];
    if (phaseRows.length <= 16) {
      layers.push({
        data: {values: phaseRows},
        mark: {type: "text", align: "left", baseline: "top", dx: 3, dy: 3, fontSize: 10,
               color: "#444444"},
        encoding: {x: {field: "t0", type: "quantitative"}, y: {value: 0},
                   text: {field: "name"}}
      });
    }
    return layers;
  }
  (data.series || []).forEach(function (g) {
    var units = [];
    g.channels.forEach(function (c) { if (units.indexOf(c.unit) < 0) units.push(c.unit); });
    var panels = units.map(function (u) {
      var rows = [];
      var mine = g.channels.filter(function (c) { return c.unit === u; });
      // One channel: its own name on the axis; several: the group's.
      var ytitle = withUnit(mine.length === 1 ? mine[0].label : g.title.toLowerCase(), u);
      g.channels.forEach(function (c) {
        if (c.unit !== u) return;
        var p = 0;
        for (var i = 0; i < c.t.length; i++) {
          // The phase of the sample (samples in time order): a line never joins two phases,
          // so the time between them (unrecorded) is not drawn as data.
          while (p + 1 < phases.length && c.t[i] > phases[p].t1) p++;
          rows.push({t: c.t[i] / tdiv, v: c.v[i], channel: c.name, phase: p});
        }
      });
      var line = {
        data: {values: rows},
        mark: {type: "line", strokeWidth: 1.2, clip: true},
        encoding: {
          x: {field: "t", type: "quantitative", title: ttitle},
          y: {field: "v", type: "quantitative", title: ytitle,
              scale: {zero: false}},
          color: {field: "channel", type: "nominal", title: "channel"},
          detail: {field: "phase", type: "nominal"},
          tooltip: [{field: "channel"}, {field: "t", title: ttitle}, {field: "v", title: u || "value"}]
        }
      };
      return {width: WIDTH, height: HEIGHT, layer: phaseLayers().concat([line]),
              resolve: {scale: {color: "independent"}}};
    });
    specs["ts-" + g.group] = panels.length === 1 ? base(panels[0])
                                                 : base({vconcat: panels});
  });

  // A sweep: each plotted figure against each swept key (the ok cases).
  if (data.sweep) {
    data.sweep.figures.forEach(function (f) {
      var charts = data.sweep.keys.map(function (k) {
        var rows = data.sweep.cases.filter(function (c) {
          return c.status === "ok" && typeof c[f.figure] === "number";
        }).map(function (c) { return {x: c[k], y: c[f.figure], case: c.case}; });
        var numeric = rows.every(function (r) { return typeof r.x === "number"; });
        return {
          width: Math.max(220, Math.floor(WIDTH / Math.max(1, data.sweep.keys.length))),
          height: HEIGHT,
          data: {values: rows},
          mark: {type: numeric ? "point" : "bar", filled: true, size: 60, color: "#1f4e79"},
          encoding: {
            x: {field: "x", type: numeric ? "quantitative" : "nominal", title: k,
                scale: numeric ? {zero: false} : undefined},
            y: {field: "y", type: "quantitative", title: withUnit(f.figure, f.unit),
                scale: {zero: false}},
            tooltip: [{field: "case"}, {field: "x", title: k}, {field: "y", title: f.figure}]
          }
        };
      });
      specs["sweep-" + f.id] = base({hconcat: charts});
    });
  }

  function fail(message) {
    console.error("tirewear report: " + message);
    document.body.dataset.renderError = String(message);
  }

  var divs = Array.prototype.slice.call(document.querySelectorAll("div.tw-plot"));
  var missing = divs.filter(function (d) { return !specs[d.dataset.plot]; });
  if (missing.length) {
    fail("no specification for plot " + missing[0].dataset.plot);
    return;
  }
  Promise.all(divs.map(function (d) {
    return vegaEmbed(d, specs[d.dataset.plot], {renderer: "svg", actions: false});
  })).then(function () {
    document.body.dataset.rendered = String(divs.length);
  }).catch(function (e) {
    fail(e && e.message ? e.message : e);
  });
})();
