// Opens an mfstab report in headless Chromium (Debian's /usr/bin/chromium through playwright-core),
// hovers and clicks a state, and prints what the page shows as JSON; saves a screenshot.
//   node test_report.js report.html i1 i2 screenshot.png
const path = require("path");
const { chromium } = require(path.join(__dirname, "node_modules", "playwright-core"));

(async () => {
  const [page_file, i1, i2, shot] = process.argv.slice(2);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: ["--no-sandbox"],
  });
  const requests = [];
  const page = await browser.newPage({ viewport: { width: 1240, height: 800 } });
  page.on("request", (r) => { if (!r.url().startsWith("file:")) requests.push(r.url()); });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto("file://" + path.resolve(page_file));
  const cell = `#map rect[data-i1="${i1}"][data-i2="${i2}"]`;
  await page.hover(cell);
  const tooltip = await page.textContent("#tooltip");
  const tooltip_visible = await page.isVisible("#tooltip");
  const tooltip_growth = Number(await page.getAttribute("#tooltip", "data-growth"));
  await page.click(cell);
  await page.waitForSelector("#branches polyline.branch1");
  const out = {
    tooltip, tooltip_visible, tooltip_growth, errors, requests,
    states: await page.locator("#map rect.state").count(),
    polylines: await page.locator("#branches polyline.branch").count(),
    points: (await page.getAttribute("#branches polyline.branch1", "points")).trim().split(/\s+/).length,
    title: await page.textContent("#branch-title"),
    l1: Number(await page.getAttribute("#branch-title", "data-l1")),
    l2: Number(await page.getAttribute("#branch-title", "data-l2")),
    min1: Number(await page.getAttribute("#min1", "data-value")),
    min2: Number(await page.getAttribute("#min2", "data-value")),
    growth: Number(await page.getAttribute("#growth", "data-value")),
  };
  await page.hover(cell); // the tooltip in the picture
  await page.screenshot({ path: shot });
  console.log(JSON.stringify(out));
  await browser.close();
})().catch((e) => { console.error(e); process.exit(1); });
