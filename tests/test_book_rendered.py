"""The rendered book in a real browser: Playwright driving Debian's Chromium, headless, offline.

Needs the HTML built by ``make book`` (``make test`` builds it first) and ``/usr/bin/chromium``.
Every page must load with no console error and no failed request; every image must have loaded;
the math must be typeset by MathJax (no raw TeX visible); the sidebar must list every chapter.
"""
from __future__ import annotations

import functools
import http.server
import re
import shutil
import threading
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
HTML = ROOT / "_build" / "html"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]

pytestmark = pytest.mark.xdist_group("browser")

#: Chapters that have no figure by design.
NO_FIGURE = {"book/13_errata"}


def chapters() -> list[str]:
    """Document names of the book, in order, from _toc.yml."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    docs = [toc["root"]]
    def walk(entries):
        for e in entries or []:
            if "file" in e:
                docs.append(e["file"])
            walk(e.get("sections"))
            for part in e.get("parts", []) or []:
                walk(part.get("chapters"))
    walk(toc.get("chapters"))
    for part in toc.get("parts", []) or []:
        walk(part.get("chapters"))
    return docs


@pytest.fixture(scope="module")
def server():
    if not (HTML / "index.html").exists():
        pytest.fail("the book is not built: run `make book` (make test does it first)")
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass
    handler = functools.partial(Quiet, directory=str(HTML))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright
    if not Path(CHROMIUM).exists():
        pytest.fail("Debian's chromium is missing: `apt-get install chromium` (make test does it as root)")
    with sync_playwright() as p:
        # Playwright gives every launch a fresh, empty profile of its own.
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


def open_page(browser, url):
    """Load ``url``; return the page and the console errors and failed requests seen while loading."""
    page = browser.new_page()
    problems = []
    page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}") if m.type == "error" else None)
    page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
    page.on("requestfailed", lambda r: problems.append(f"failed request: {r.url}"))
    page.on("response", lambda r: problems.append(f"HTTP {r.status}: {r.url}") if r.status >= 400 else None)
    page.goto(url, wait_until="networkidle")
    page.wait_for_function("() => !window.MathJax || !MathJax.startup || MathJax.startup.promise !== undefined")
    page.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
    page.wait_for_load_state("networkidle")
    return page, problems


@pytest.mark.parametrize("doc", chapters())
def test_page_loads_cleanly(server, browser, doc):
    page, problems = open_page(browser, f"{server}/{doc}.html")
    try:
        assert problems == []
        broken = page.evaluate("() => [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src)")
        assert broken == []
        if doc not in NO_FIGURE:
            assert page.locator("article img").count() > 0, "a chapter with figures shows none"
        text = page.inner_text("article")
        assert not re.search(r"\\tag\{|\\begin\{|\$\$", text), "raw TeX is visible: MathJax did not typeset it"
        assert page.locator("mjx-merror").count() == 0, "MathJax reports an error in an equation"
        if page.locator("div.math").count():
            assert page.locator("mjx-container").count() >= page.locator("div.math").count()
    finally:
        page.close()


SLIDER_FIGURES = """() => [...document.querySelectorAll('.widget-vbox')]
    .filter(v => v.querySelector(':scope > .widget-slider'))
    .map(v => { const img = v.querySelector(':scope > .widget-box img'); return img ? img.src : null; })"""


@pytest.mark.parametrize("doc", chapters())
def test_every_slider_changes_its_figure(server, browser, doc):
    page, problems = open_page(browser, f"{server}/{doc}.html")
    try:
        before = page.evaluate(SLIDER_FIGURES)
        handles = page.locator(".widget-vbox > .widget-slider .noUi-handle")
        assert handles.count() == len(before)
        for i in range(handles.count()):
            handles.nth(i).scroll_into_view_if_needed()
            handles.nth(i).focus()
            page.keyboard.press("ArrowRight")
            page.wait_for_timeout(300)     # key presses in quick succession can trip the widget bundle
            after = page.evaluate(SLIDER_FIGURES)
            assert after[i] and after[i] != before[i], f"slider {i + 1} did not change its figure"
        assert problems == []
    finally:
        page.close()


def test_sidebar_lists_every_chapter(server, browser):
    docs = chapters()
    page, _ = open_page(browser, f"{server}/{docs[0]}.html")
    try:
        hrefs = page.eval_on_selector_all(".bd-sidebar-primary a", "els => els.map(e => e.href)")
        listed = {re.sub(r"(\.html)?(#.*)?$", "", h.removeprefix(server + "/")) for h in hrefs}
        assert [d for d in docs if d not in listed] == []
    finally:
        page.close()


def test_readme_picture_is_a_figure_the_build_produced():
    import hashlib
    readme = (ROOT / "README.md").read_text()
    m = re.search(r"!\[[^\]]*\]\(([^)]+\.png)\)", readme)
    assert m, "README.md has no picture"
    digest = lambda p: hashlib.sha256(p.read_bytes()).hexdigest()
    built = {digest(p) for p in (HTML / "_images").glob("*.png")}
    assert digest(ROOT / m.group(1)) in built
