#include "app/bench/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vfc {
namespace {

constexpr const char* kColors[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1"};
constexpr double kWidth = 960, kHeight = 420, kLeft = 70, kRight = 20, kTop = 40, kBottom = 150;
// Line series past the palette: solid, dashed, then dotted (21 distinct styles).
std::string dashOf(size_t series) {
    const size_t round = series / 7;
    return round == 0 ? "" : round == 1 ? " stroke-dasharray=\"6 3\"" : " stroke-dasharray=\"1.5 2.5\"";
}

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else out += c;
    }
    return out;
}

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a, b, c, d);
    return buf;
}

// A "nice" upper bound for the y axis and its tick step.
std::pair<double, double> niceAxis(double maxValue) {
    if (!(maxValue > 0)) maxValue = 1;
    const double mag = std::pow(10.0, std::floor(std::log10(maxValue)));
    for (double step : {0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 2.5, 5.0, 10.0})
        if (maxValue / (step * mag) <= 8) return {std::ceil(maxValue / (step * mag)) * step * mag, step * mag};
    return {maxValue, maxValue / 4};
}

std::string frame(const std::string& title, const std::string& yLabel, double yMax, double yStep,
                  double plotW, double plotH) {
    std::string s = fmt("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" font-family=\"sans-serif\" "
                        "font-size=\"11\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                        kWidth, kHeight);
    s += fmt("<text x=\"%g\" y=\"22\" font-size=\"14\" text-anchor=\"middle\">", kWidth / 2) + escape(title) + "</text>\n";
    for (double y = 0; y <= yMax + 1e-9; y += yStep) {
        const double py = kTop + plotH - y / yMax * plotH;
        s += fmt("<line x1=\"%g\" x2=\"%g\" y1=\"%g\" y2=\"%g\" stroke=\"#ddd\"/>", kLeft, kLeft + plotW, py, py);
        s += fmt("<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%g</text>\n", kLeft - 5, py + 4, y);
    }
    s += fmt("<text transform=\"translate(16,%g) rotate(-90)\" text-anchor=\"middle\">", kTop + plotH / 2) +
         escape(yLabel) + "</text>\n";
    return s;
}

// One swatch per series; `lines` draws each as its line (dashed past the palette) instead of a box.
std::string legend(const std::vector<ChartSeries>& series, bool lines = false) {
    std::string s;
    for (size_t i = 0; i < series.size(); ++i) {
        const double x = kLeft + 150.0 * double(i % 6), y = kHeight - 18 - 14.0 * double(i / 6);
        if (lines)
            s += fmt("<line x1=\"%g\" x2=\"%g\" y1=\"%g\" y2=\"%g\" stroke-width=\"2\"", x - 4, x + 10, y - 4, y - 4) +
                 dashOf(i) + " stroke=\"" + kColors[i % 7] + "\"/>";
        else
            s += fmt("<rect x=\"%g\" y=\"%g\" width=\"10\" height=\"10\" fill=\"", x, y - 9) + kColors[i % 7] + "\"/>";
        s += fmt("<text x=\"%g\" y=\"%g\">", x + 14, y) + escape(series[i].name) + "</text>\n";
    }
    return s;
}

}  // namespace

std::string svgBarChart(const std::string& title, const std::vector<std::string>& categories,
                        const std::vector<ChartSeries>& series, const std::string& yLabel) {
    double maxV = 1;
    for (const auto& s : series)
        for (double v : s.values) maxV = std::max(maxV, v);
    const auto [yMax, yStep] = niceAxis(maxV);
    const double plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
    std::string s = frame(title, yLabel, yMax, yStep, plotW, plotH);
    const double groupW = plotW / double(std::max<size_t>(1, categories.size()));
    const double barW = groupW * 0.8 / double(std::max<size_t>(1, series.size()));
    for (size_t c = 0; c < categories.size(); ++c) {
        const double gx = kLeft + groupW * double(c) + groupW * 0.1;
        for (size_t k = 0; k < series.size(); ++k) {
            const double v = c < series[k].values.size() ? series[k].values[c] : 0;
            const double h = std::max(0.0, v) / yMax * plotH;
            s += fmt("<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"", gx + barW * double(k),
                     kTop + plotH - h, barW, h) +
                 kColors[k % 7] + "\"><title>" + escape(series[k].name + " " + categories[c]) + fmt(": %.2f", v) +
                 "</title></rect>\n";
        }
        s += fmt("<text transform=\"translate(%g,%g) rotate(40)\">", gx + groupW * 0.3, kTop + plotH + 12) +
             escape(categories[c]) + "</text>\n";
    }
    if (yMax >= 1) {
        const double py = kTop + plotH - 1.0 / yMax * plotH;
        s += fmt("<line x1=\"%g\" x2=\"%g\" y1=\"%g\" y2=\"%g\" stroke=\"black\" stroke-dasharray=\"4 3\"/>\n", kLeft,
                 kLeft + plotW, py, py);
    }
    return s + legend(series) + "</svg>\n";
}

std::string svgLineChart(const std::string& title, const std::vector<ChartSeries>& series, const std::string& xLabel,
                         const std::string& yLabel) {
    double maxV = 0;
    size_t n = 0;
    for (const auto& s : series) {
        for (double v : s.values) maxV = std::max(maxV, v);
        n = std::max(n, s.values.size());
    }
    const auto [yMax, yStep] = niceAxis(maxV);
    const double plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
    std::string s = frame(title, yLabel, yMax, yStep, plotW, plotH);
    for (size_t k = 0; k < series.size(); ++k) {
        s += "<polyline fill=\"none\" stroke-width=\"1.2\" stroke=\"" + std::string(kColors[k % 7]) + "\" points=\"";
        for (size_t i = 0; i < series[k].values.size(); ++i) {
            const double x = kLeft + plotW * double(i) / double(std::max<size_t>(1, n - 1));
            const double y = kTop + plotH - std::min(series[k].values[i], yMax) / yMax * plotH;
            s += fmt("%.1f,%.1f ", x, y);
        }
        s += "\"/>\n";
    }
    s += fmt("<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">", kLeft + plotW / 2, kTop + plotH + 30) + escape(xLabel) +
         "</text>\n";
    return s + legend(series) + "</svg>\n";
}

std::string svgLogLogChart(const std::string& title, const std::vector<double>& xs,
                           const std::vector<ChartSeries>& series, const std::string& xLabel,
                           const std::string& yLabel) {
    double xLo = HUGE_VAL, xHi = -HUGE_VAL, yLo = HUGE_VAL, yHi = -HUGE_VAL;
    for (double x : xs)
        if (x > 0) xLo = std::min(xLo, x), xHi = std::max(xHi, x);
    for (const auto& sr : series)
        for (double v : sr.values)
            if (v > 0) yLo = std::min(yLo, v), yHi = std::max(yHi, v);
    if (!(xLo <= xHi)) xLo = 1, xHi = 10;
    if (!(yLo <= yHi)) yLo = 1, yHi = 10;
    // Whole decades around the data.
    const double dx0 = std::floor(std::log10(xLo)), dx1 = std::max(dx0 + 1, std::ceil(std::log10(xHi)));
    const double dy0 = std::floor(std::log10(yLo)), dy1 = std::max(dy0 + 1, std::ceil(std::log10(yHi)));
    const double plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
    auto px = [&](double x) { return kLeft + (std::log10(x) - dx0) / (dx1 - dx0) * plotW; };
    auto py = [&](double y) { return kTop + plotH - (std::log10(y) - dy0) / (dy1 - dy0) * plotH; };
    std::string s = fmt("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" font-family=\"sans-serif\" "
                        "font-size=\"11\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                        kWidth, kHeight);
    s += fmt("<text x=\"%g\" y=\"22\" font-size=\"14\" text-anchor=\"middle\">", kWidth / 2) + escape(title) + "</text>\n";
    for (double d = dy0; d <= dy1 + 1e-9; ++d) {
        const double y = py(std::pow(10.0, d));
        s += fmt("<line x1=\"%g\" x2=\"%g\" y1=\"%g\" y2=\"%g\" stroke=\"#ddd\"/>", kLeft, kLeft + plotW, y, y);
        s += fmt("<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%g</text>\n", kLeft - 5, y + 4, std::pow(10.0, d));
    }
    for (double d = dx0; d <= dx1 + 1e-9; ++d) {
        const double x = px(std::pow(10.0, d));
        s += fmt("<line x1=\"%g\" x2=\"%g\" y1=\"%g\" y2=\"%g\" stroke=\"#ddd\"/>", x, x, kTop, kTop + plotH);
        s += fmt("<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">1e%g</text>\n", x, kTop + plotH + 14, d);
    }
    s += fmt("<text transform=\"translate(16,%g) rotate(-90)\" text-anchor=\"middle\">", kTop + plotH / 2) +
         escape(yLabel) + "</text>\n";
    s += fmt("<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">", kLeft + plotW / 2, kTop + plotH + 32) + escape(xLabel) +
         "</text>\n";
    for (size_t k = 0; k < series.size(); ++k) {
        s += "<polyline fill=\"none\" stroke-width=\"1.5\"" + dashOf(k) + " stroke=\"" + std::string(kColors[k % 7]) +
             "\" points=\"";
        for (size_t i = 0; i < series[k].values.size() && i < xs.size(); ++i)
            if (series[k].values[i] > 0 && xs[i] > 0) s += fmt("%.1f,%.1f ", px(xs[i]), py(series[k].values[i]));
        s += "\"/>\n";
    }
    return s + legend(series, true) + "</svg>\n";
}

}  // namespace vfc
