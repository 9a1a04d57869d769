#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Screenshot of Planner Arena's "Overall performance" plot, for scripts/plannerarena.

Planner Arena is a Shiny app: the page is empty until the websocket session has built the
widgets and the server has rendered the plot, so a plain `chromium --headless --screenshot`
catches a blank page. This drives Debian's chromium through chromium-driver (python3-selenium),
selects the attribute and every planner, waits until the plot image has arrived and stopped
changing, and saves a PNG of the window.

Run with /usr/bin/python3 (Debian's python3-selenium is not on other interpreters' paths).
Exit status: 0 saved; 1 failure (message on stderr); 2 Planner Arena showed an error in place of
the plot (the message is printed, and the screenshot is still saved to show it).
"""

import argparse
import json
import sys
import time

try:
    from selenium import webdriver
    from selenium.common.exceptions import WebDriverException
    from selenium.webdriver.chrome.service import Service
except ImportError as e:
    sys.exit(f"plannerarena_screenshot: error: python3-selenium is missing ({e}); run scripts/plannerarena --install")

ME = "plannerarena_screenshot"
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"

# The state of the Overall performance page, read in one go so that decisions see one moment.
PAGE_STATE_JS = """
const $ = window.jQuery;
const state = {connected: !!(window.Shiny && Shiny.shinyapp && Shiny.shinyapp.isConnected()),
               busy: document.documentElement.classList.contains('shiny-busy')};
const attr = document.getElementById('perf_attr');
state.attr_ready = !!(attr && attr.selectize);
state.attr = attr ? attr.value : null;
state.attr_choices = attr && attr.selectize ? Object.keys(attr.selectize.options) : [];
state.planners = Array.from(document.querySelectorAll('input[name="perf_planners"]'))
    .map(b => ({value: b.value, checked: b.checked}));
const plot = document.getElementById('perf_plot');
state.plot_recalculating = !!(plot && plot.classList.contains('recalculating'));
state.plot_error = plot && plot.classList.contains('shiny-output-error') ? plot.innerText.trim() : null;
const img = plot ? plot.querySelector('img') : null;
state.plot_src = img && img.src.startsWith('data:image') ? img.src.length + ':' + img.src.slice(-64) : null;
return JSON.stringify(state);
"""


def page_state(driver):
    return json.loads(driver.execute_script(PAGE_STATE_JS))


def fail(message):
    print(f"{ME}: error: {message}", file=sys.stderr)
    sys.exit(1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", required=True, help="Planner Arena URL with the database preloaded")
    parser.add_argument("--out", required=True, help="PNG file to write")
    parser.add_argument("--attribute", default="time", help="runs column to plot (default: time)")
    parser.add_argument("--timeout", type=float, default=120, help="seconds to wait for the plot")
    parser.add_argument("--settle", type=float, default=3, help="seconds the plot must stay unchanged")
    parser.add_argument("--size", default="1280,960", help="window size W,H in pixels")
    parser.add_argument("--log", help="file for chromedriver's and the page's console log")
    parser.add_argument("--expect", action="append", default=[],
                        help="planner that must be shown on the plotted page (repeatable); fail otherwise")
    args = parser.parse_args()

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
                 "--hide-scrollbars", f"--window-size={args.size}"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    service = Service(CHROMEDRIVER, log_path=args.log) if args.log else Service(CHROMEDRIVER)
    try:
        driver = webdriver.Chrome(service=service, options=options)
    except WebDriverException as e:
        fail(f"cannot start headless chromium via {CHROMEDRIVER}: {e.msg or e}")

    status = 0
    try:
        driver.set_page_load_timeout(args.timeout)
        driver.get(args.url)
        deadline = time.monotonic() + args.timeout
        attribute_set = planners_set = False
        last_src, stable_since = None, None
        state = {}
        while True:
            if time.monotonic() > deadline:
                fail(f"the plot did not render within {args.timeout:.0f} s at {args.url} (last page state: {state})")
            state = page_state(driver)
            if not (state["connected"] and state["attr_ready"] and state["planners"]):
                time.sleep(0.5)
                continue
            if not attribute_set:
                if args.attribute not in state["attr_choices"]:
                    fail(f"Planner Arena offers no attribute '{args.attribute}' (it offers: {', '.join(state['attr_choices'])})")
                driver.execute_script("document.getElementById('perf_attr').selectize.setValue(arguments[0]);",
                                      args.attribute)
                attribute_set = True
                continue
            if not planners_set:
                # Planner Arena ticks only the first 4 planners; show them all.
                driver.execute_script(
                    "document.querySelectorAll('input[name=\"perf_planners\"]').forEach("
                    "b => { if (!b.checked) b.click(); });"
                    "document.querySelectorAll('.alert-dismissible .close').forEach(b => b.click());")
                planners_set = True
                stable_since = None
                time.sleep(1)
                continue
            if state["busy"] or state["plot_recalculating"] or state["attr"] != args.attribute:
                stable_since = None
                time.sleep(0.5)
                continue
            current = state["plot_error"] or state["plot_src"]
            if current is None:
                time.sleep(0.5)
                continue
            if current != last_src:
                last_src, stable_since = current, time.monotonic()
            elif time.monotonic() - stable_since >= args.settle:
                break
            time.sleep(0.5)

        if state["plot_error"]:
            print(f"{ME}: Planner Arena shows an error instead of the '{args.attribute}' plot: "
                  f"{state['plot_error']!r}", file=sys.stderr)
            status = 2
        if not driver.save_screenshot(args.out):
            fail(f"chromium could not write the screenshot {args.out}")
        planners = [p["value"] for p in state["planners"] if p["checked"]]
        page_text = driver.find_element("tag name", "body").text
        for name in args.expect:
            # Checkboxes carry the database's name; the plot's axis shows it without the prefix.
            shown = name.removeprefix("geometric_").removeprefix("control_")
            if name not in planners or shown not in page_text:
                fail(f"planner '{name}' is not on the page (plotted: {', '.join(planners)}); screenshot: {args.out}")
        print(f"{ME}: '{args.attribute}' for {', '.join(planners)} -> {args.out}", file=sys.stderr)
    except WebDriverException as e:
        fail(f"browser session at {args.url} failed: {e.msg or e}")
    finally:
        if args.log:
            try:
                with open(args.log, "a", encoding="utf-8") as f:
                    for entry in driver.get_log("browser"):
                        f.write(f"console {entry.get('level')}: {entry.get('message')}\n")
            except (OSError, WebDriverException):
                pass
        driver.quit()
    return status


if __name__ == "__main__":
    sys.exit(main())
