#!/usr/bin/env python3
"""Opens syncopt's report.html in headless Chromium as a reviewer would, and checks what they see.

The network is blocked (no proxy can be reached, every host fails to resolve, and every
non-file request is refused through the DevTools protocol); the test then asserts: no console
error or uncaught exception, no request other than the report file itself, the verdict banner
present, every figure rendered with a non-zero size, a screenshot that is not blank, and a
print-to-PDF whose pages are A4. Screenshots and the PDF stay under --out for a person to see.

With --compare-set it opens `check --compare-set`'s compare.html instead and checks its figures and
that every number of its tables is compare.json's.

Chromium is driven over --remote-debugging-pipe (file descriptors 3 and 4, NUL-terminated JSON
messages), so nothing beyond Python's standard library is needed. Exit status: 0 passed, 1 a
check failed, 77 skipped (no chromium on PATH).
"""

import argparse
import base64
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

A4_POINTS = (595.28, 841.89)  # 210 mm x 297 mm


class Browser:
    """One headless Chromium and one page, over the DevTools pipe."""

    def __init__(self, chromium, profile):
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()
        args = [
            chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
            "--user-data-dir=" + profile, "--no-first-run", "--no-default-browser-check",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            "--disable-extensions", "--proxy-server=127.0.0.1:9", "--host-resolver-rules=MAP * ~NOTFOUND",
            "--window-size=1280,1600", "about:blank",
        ]
        # fd 3 reads commands, fd 4 writes replies (Chromium's convention). Pipes are not inherited;
        # dup2 makes inheritable copies at 3 and 4, and close_fds=False keeps them (close_fds would
        # close them after preexec_fn).
        def wire():
            # The pipe's own numbers may be 3 or 4 already: copy them out of the way first.
            command, reply = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(command, 3)
            os.dup2(reply, 4)
            os.set_inheritable(3, True)
            os.set_inheritable(4, True)
        self.process = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.DEVNULL, close_fds=False,
                                        preexec_fn=wire, start_new_session=True)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []
        self.session = None

    def close(self):
        try:
            self.send("Browser.close", session=False, wait=False)
        except OSError:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(self.process.pid, 9)
            self.process.wait()

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("chromium did not answer in time")
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=True, wait=True, timeout=60):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        if not wait:
            return None
        deadline = time.monotonic() + timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(method + ": " + json.dumps(reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method, timeout=60):
        deadline = time.monotonic() + timeout
        for event in self.events:
            if event.get("method") == method:
                return event
        while True:
            event = self._read_message(deadline)
            self.events.append(event)
            if event.get("method") == method:
                return event


def png_pixels(data):
    """(width, height, rows of RGB(A) bytes) of an 8-bit, non-interlaced PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and interlace == 0 and colour in (2, 6), "unexpected PNG format"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + b) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 0xFF
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def not_blank(png):
    """The share of non-white pixels and the number of distinct colours of a screenshot."""
    width, height, channels, rows = png_pixels(png)
    colours, inked = set(), 0
    for row in rows[::4]:
        for x in range(0, width * channels, channels * 4):
            pixel = row[x:x + 3]
            colours.add(pixel)
            if min(pixel) < 235:
                inked += 1
    samples = ((height + 3) // 4) * ((width + 3) // 4)
    return inked / samples, len(colours)


def pdf_page_sizes(pdf):
    """Every page's MediaBox width and height in points."""
    return [(float(m.group(3)) - float(m.group(1)), float(m.group(4)) - float(m.group(2)))
            for m in re.finditer(rb"/MediaBox\s*\[\s*([-\d.]+)\s+([-\d.]+)\s+([-\d.]+)\s+([-\d.]+)\s*\]", pdf)]


def compare_checks(layout, figures, shot, pdf, json_path, check, failures, out):
    """The comparison page: three figures a gear, each drawn, and every number of its tables the JSON's."""
    data = json.load(open(json_path, encoding="utf-8"))
    check(layout["banner"] is not None and "Design comparison" in layout["banner"], "the comparison's banner is there")
    gears = data["gears"]
    check(len(figures) == 3 * len(gears), "3 figures a gear (scope, drag map, window), found %d" % len(figures))
    small = [f["id"] for f in figures if f["width"] < 300 or f["height"] < 200]
    check(not small, "every figure rendered with a real size" + ("" if not small else ": too small " + ", ".join(small)))
    check(all(f["caption"].startswith("Figure %d." % (i + 1)) for i, f in enumerate(figures)), "figures numbered in order")
    check(any("A (solid" in f["caption"] for f in figures), "the scope overlays A and B")
    tables = layout["tables"]
    verdicts = tables[0]
    for g, row in zip(gears, verdicts[1:]):
        ms = lambda side: "%.1f" % (g[side]["engagement_time_s"] * 1e3) if g[side]["engagement_time_s"] is not None else "-"
        check(row[0] == str(g["gear"]) and row[3] == ms("a") and row[4] == ms("b"),
              "gear %d: the verdict table's times are the JSON's (%s)" % (g["gear"], row))
    pct = lambda m: "-" if m is None else "%.1f" % (m * 100)
    rest = iter(tables[1:])  # per gear: its margins, then (where any differ) its inputs
    for g in gears:
        margins = next(rest, [])
        shown = {row[0]: row[1:] for row in margins[1:]}
        wrong = [c["name"] for c in g["constraints"]
                 if shown.get(c["name"]) != [pct(c["margin_a"]), pct(c["margin_b"]), pct(c["difference"])]]
        check(not wrong and len(shown) == len(g["constraints"]),
              "gear %d: every margin on the page is the JSON's%s" % (g["gear"], "" if not wrong else ": " + ", ".join(wrong)))
        keys = [row[0] for row in next(rest, [])[1:]] if g["changed"] else []
        check(keys == [c["key"] for c in g["changed"]], "gear %d: the inputs that differ are the JSON's (%s)" % (g["gear"], keys))
    inked, colours = not_blank(shot)
    check(inked > 0.03 and colours > 20, "the screenshot is not blank (%.1f %% inked, %d colours)" % (inked * 100, colours))
    pages = pdf_page_sizes(pdf)
    a4 = [p for p in pages if abs(p[0] - A4_POINTS[0]) < 2 and abs(p[1] - A4_POINTS[1]) < 2]
    check(len(pages) >= 2 and len(a4) == len(pages), "print-to-PDF: %d pages, all A4 (%d)" % (len(pages), len(a4)))
    print("screenshots and PDF in " + out)
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--syncopt", required=True, help="the syncopt executable")
    parser.add_argument("--case", required=True, help="the case file to report on")
    parser.add_argument("--out", required=True, help="directory for the report, screenshots and PDF (replaced)")
    parser.add_argument("--cycle", help="a drive cycle: the report of check --transmission, its transmission page in front")
    parser.add_argument("--gear", help="a one-gear report (check --gear N): its inputs are that gear's alone")
    parser.add_argument("--compare-set", action="append", default=[],
                        help="KEY=VALUE (repeatable): the page of check --gear 4 --compare-set, the case against itself so changed")
    args = parser.parse_args()

    chromium = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")
    if not chromium:
        print("skipped: no chromium on PATH (Debian: apt-get install chromium)")
        return 77
    out = os.path.abspath(args.out)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    report_dir = os.path.join(out, "report")
    command = [args.syncopt, "--case", args.case, "check", "--out", report_dir]
    if args.cycle:
        command += ["--transmission", "--cycle", args.cycle]
    if args.compare_set:
        command += ["--gear", "4"] + [word for s in args.compare_set for word in ("--compare-set", s)]
    if args.gear:
        command += ["--gear", args.gear]
    subprocess.run(command, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=600)
    report = os.path.join(report_dir, "compare.html" if args.compare_set else "report.html")
    url = "file://" + report

    failures = []
    def check(condition, what):
        print(("ok    " if condition else "FAIL  ") + what)
        if not condition:
            failures.append(what)

    with tempfile.TemporaryDirectory(prefix="syncopt_chromium_") as profile:
        browser = Browser(chromium, profile)
        try:
            target = browser.send("Target.createTarget", {"url": "about:blank"}, session=False)
            attached = browser.send("Target.attachToTarget", {"targetId": target["targetId"], "flatten": True}, session=False)
            browser.session = attached["sessionId"]
            for domain in ("Page", "Runtime", "Log", "Network"):
                browser.send(domain + ".enable")
            # Refuse every request that is not a local file, and count them all.
            browser.send("Network.setBlockedURLs", {"urls": ["http://*", "https://*", "ws://*", "wss://*", "ftp://*", "data:*"]})
            browser.send("Emulation.setDeviceMetricsOverride", {"width": 1280, "height": 1600, "deviceScaleFactor": 1, "mobile": False})
            browser.events.clear()
            browser.send("Page.navigate", {"url": url})
            browser.wait_for("Page.loadEventFired")
            time.sleep(0.5)  # late console messages
            layout = browser.send("Runtime.evaluate", {"returnByValue": True, "expression": """(() => {
                const figures = [...document.querySelectorAll('figure')].map(f => {
                  const svg = f.querySelector('svg'); const r = svg ? svg.getBoundingClientRect() : {width: 0, height: 0};
                  return {id: f.id, width: r.width, height: r.height, caption: (f.querySelector('figcaption') || {}).textContent || ''};
                });
                const banner = document.querySelector('#verdict');
                // The contents' and the summary's links: an anchor must name an element, a file a file.
                const links = [...document.querySelectorAll('ul.toc a, #summary a')].map(a => {
                  const href = a.getAttribute('href');
                  return {href, text: a.textContent, resolves: href.startsWith('#') ? !!document.getElementById(href.slice(1)) : null};
                });
                const page = document.querySelector('#transmission');
                const sections = [...document.querySelectorAll('section')].map(s => s.id);
                const toned = page ? [...page.querySelectorAll('td')].filter(td => ['ok', 'tight', 'bad'].includes(td.className)).length : 0;
                const inputs = document.querySelector('#inputs');
                const order = [...document.querySelectorAll('section')].map(s => s.id);
                // A comparison's tables as text: the verdicts, then per gear its margins and inputs.
                const tables = [...document.querySelectorAll('table')].map(t => [...t.querySelectorAll('tr')].map(
                  tr => [...tr.querySelectorAll('th, td')].map(c => c.textContent.trim())));
                return {figures, tables, order, inputs: inputs ? inputs.innerText : null,
                        banner: banner ? banner.innerText : null, height: document.documentElement.scrollHeight,
                        title: document.title, links, gears: document.querySelectorAll('section.gear').length,
                        transmission: page ? {toned, text: page.innerText, before_gears: sections.indexOf('transmission') < sections.indexOf('gear-1')} : null};
            })()"""})["result"]["value"]
            # In print, a heading stays with what follows it.
            browser.send("Emulation.setEmulatedMedia", {"media": "print"})
            printed = browser.send("Runtime.evaluate", {"returnByValue": True, "expression": """(() => {
                const after = sel => { const e = document.querySelector(sel); return e ? getComputedStyle(e).breakAfter : null; };
                return {h2: after('section.gear h2'), h3: after('section h3')};
            })()"""})["result"]["value"]
            browser.send("Emulation.setEmulatedMedia", {"media": ""})
            shot = base64.b64decode(browser.send("Page.captureScreenshot", {"format": "png"})["data"])
            with open(os.path.join(out, "report_first_screen.png"), "wb") as f:
                f.write(shot)
            full = base64.b64decode(browser.send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True,
                                                                            "clip": {"x": 0, "y": 0, "width": 1280,
                                                                                     "height": min(layout["height"], 16000), "scale": 0.5}})["data"])
            with open(os.path.join(out, "report_full_page.png"), "wb") as f:
                f.write(full)
            pdf = base64.b64decode(browser.send("Page.printToPDF", {"preferCSSPageSize": True, "printBackground": True},
                                                timeout=120)["data"])
            with open(os.path.join(out, "report.pdf"), "wb") as f:
                f.write(pdf)
        finally:
            browser.close()

    events = browser.events
    errors = [e for e in events if e.get("method") == "Runtime.exceptionThrown"
              or (e.get("method") == "Runtime.consoleAPICalled" and e["params"].get("type") in ("error", "assert"))
              or (e.get("method") == "Log.entryAdded" and e["params"]["entry"].get("level") == "error")]
    requests = [e["params"]["request"]["url"] for e in events if e.get("method") == "Network.requestWillBeSent"]
    check(not errors, "no console error or exception" + ("" if not errors else ": " + json.dumps(errors[0])[:300]))
    check(requests == [url] or requests == [], "no request but the report itself" + ("" if requests in ([url], []) else ": " + ", ".join(requests[:5])))
    if args.compare_set:
        return compare_checks(layout, layout["figures"], shot, pdf, os.path.join(report_dir, "compare.json"), check, failures, out)
    check(layout["banner"] is not None and "Verdict:" in layout["banner"], "the verdict banner is there")
    figures = layout["figures"]
    expected = (5 if args.gear else 30) + (1 if args.cycle else 0)
    check(len(figures) == expected, "%d figures (5 a gear%s), found %d" % (expected, ", the transmission's" if args.cycle else "", len(figures)))
    if args.gear:
        inputs = layout["inputs"] or ""
        check("where it differs" not in inputs and "were not checked: their inputs are left out" in inputs,
              "a one-gear report lists that gear's inputs alone")
        order = layout["order"]
        check("summary" in order and "contents" in order and order.index("summary") < order.index("contents"),
              "a one-gear report's summary is on the verdict's page, before the contents (%s)" % order[:4])
    if args.cycle:
        page = layout["transmission"]
        check(page is not None and page["before_gears"], "the transmission page is there, in front of the gear pages")
        check(page is not None and page["toned"] >= 6 * 4, "its matrix is coloured (%d toned cells)" % (page["toned"] if page else 0))
        check(page is not None and "Cycle-weighted mean engagement time" in page["text"] and "S24" in page["text"],
              "it states the cycle-weighted mean and each synchroniser's verdict")
        check(figures and figures[0]["caption"].startswith("Figure 1. The transmission"), "the schematic is figure 1")
    small = [f["id"] for f in figures if f["width"] < 300 or f["height"] < 200]
    check(not small, "every figure rendered with a real size" + ("" if not small else ": too small " + ", ".join(small)))
    numbered = all(f["caption"].startswith("Figure %d." % (i + 1)) for i, f in enumerate(figures))
    check(numbered, "figures numbered in order, each with its caption")
    inked, colours = not_blank(shot)
    check(inked > 0.03 and colours > 20, "the screenshot is not blank (%.1f %% inked, %d colours)" % (inked * 100, colours))
    links = layout["links"]
    anchors = [l for l in links if l["href"].startswith("#")]
    files = [l for l in links if not l["href"].startswith("#")]
    check(len(anchors) >= layout["gears"] * 2 + 4, "contents and summary link every section and gear (%d anchors)" % len(anchors))
    broken = [l["href"] for l in anchors if not l["resolves"]] + \
             [l["href"] for l in files if not os.path.isfile(os.path.join(report_dir, l["href"]))]
    check(not broken, "every link of the contents and the summary resolves" + ("" if not broken else ": " + ", ".join(broken)))
    check(len(files) >= 2, "the contents link the theory manual copied beside the report")
    # Inside the copies, every link to another file resolves beside the report (they link each other and the decisions).
    dead, followed = [], 0
    for name in sorted(os.listdir(report_dir)):
        if name.startswith("theory_") and name.endswith(".md"):
            text = open(os.path.join(report_dir, name), encoding="utf-8").read()
            for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
                if "://" in target:
                    continue
                followed += 1
                if not os.path.isfile(os.path.join(report_dir, target)):
                    dead.append(name + " -> " + target)
    check(followed > 0 and not dead, "the theory copies' %d links to files resolve%s" % (followed, "" if not dead else ": " + ", ".join(dead[:5])))
    html_text = open(report, encoding="utf-8").read()
    check("file://" not in html_text, "no file:// link (a path of the machine that wrote it)")
    check(printed["h2"] == "avoid" and printed["h3"] == "avoid", "in print, headings stay with what follows them (%s)" % printed)
    pages = pdf_page_sizes(pdf)
    gears = layout["gears"]
    check(not args.gear or gears == 1, "one gear section (%d)" % gears)
    # Two figures a page, the scope a page of its own: about four pages a gear (issue 23 measured 37 for six).
    check(gears + 3 <= len(pages) <= 5 * gears + 6, "printed length: %d pages for %d gears (at most %d)" % (len(pages), gears, 5 * gears + 6))
    a4 = [p for p in pages if abs(p[0] - A4_POINTS[0]) < 2 and abs(p[1] - A4_POINTS[1]) < 2]
    check(len(pages) >= 6 and len(a4) == len(pages), "print-to-PDF: %d pages, all A4 (%d)" % (len(pages), len(a4)))
    print("screenshots and PDF in " + out)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
