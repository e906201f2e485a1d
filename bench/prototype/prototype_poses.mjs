// Replays logs in the report's prototype (its unmodified site, served on --port) in headless
// Chromium and writes, per log, every animated object's joints at each 16 ms step of its clock:
// `joints` as it draws them (bending and its own velocity skinning) and `plain` (bending alone, its
// LBS skeleton), in the world, with the object's effector (Polyp's joint numbering), height and
// parent. Run through run.sh. A reference to hold Polyp's replay against, not code to copy.
//   node prototype_poses.mjs --port P --out DIR [--steps N] LOG_BASENAME...
import { chromium } from 'playwright-core';
import fs from 'fs';
import path from 'path';

const argv = process.argv.slice(2);
function option(name, fallback) {
  const i = argv.indexOf('--' + name);
  if (i < 0) return fallback;
  const value = argv[i + 1];
  argv.splice(i, 2);
  return value;
}
const port = parseInt(option('port', '8768'));
const out = option('out', 'prototype-poses');
const steps = parseInt(option('steps', '400'));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
fs.mkdirSync(out, { recursive: true });
for (const log of argv) {
  const cut = log.lastIndexOf('_');
  const context = await browser.newContext({ viewport: { width: 640, height: 480 } });
  await context.route('**/*', r => (new URL(r.request().url()).hostname === '127.0.0.1' ? r.continue() : r.abort()));
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', e => errors.push(e.message));
  await page.goto(`http://127.0.0.1:${port}/index.html`, { waitUntil: 'load', timeout: 120000 });
  await page.waitForFunction(() => window.renderer && typeof objects !== 'undefined', null, { timeout: 120000 });
  const result = await page.evaluate(async ({ name, scene, steps }) => {
    const gui = await import('/js/gui.js');
    const init = await import('/js/init.js');
    const files = await import('/js/fileReader.js');
    const main = await import('/js/main.js');
    const THREE = await import('three');
    animation.isAnimating = false;
    gui.settings.scenes = scene;
    init.loadScene(scene);
    gui.settings.name = name;
    await files.loadFromTXT();
    for (let k = 1; k < saveHistoric.length; k++) files.next();
    const world = bone => { bone.updateWorldMatrix(true, false); const w = new THREE.Vector3(); bone.getWorldPosition(w); return [w.x, w.y, w.z]; };
    const animated = [];
    for (let i = 0; i < objects.length; i++) if (objects[i].lengthPath > 0) animated.push(i);
    const paths = {};
    for (const i of animated) {
      const o = objects[i];
      paths[i] = { effector: o.effector, height: o.height, parent: objects.indexOf(o.parent.object), joints: [], plain: [] };
    }
    animation.currentTime = 0;
    for (let s = 0; s < steps; s++) {
      main.updateAnimation(animation.currentTime, root);
      for (const i of animated) {  // the prototype's bones[k + 1] is Polyp's joint k
        paths[i].joints.push(objects[i].bones.slice(1).map(world));
        paths[i].plain.push(objects[i].lbs.slice(1).map(world));
      }
      animation.currentTime += 16;
    }
    return { log: name + '_' + scene, objects: objects.length, paths };
  }, { name: log.slice(0, cut), scene: log.slice(cut + 1), steps });
  result.errors = errors.slice(0, 10);
  fs.writeFileSync(path.join(out, `${log}.json`), JSON.stringify(result));
  console.log(`${log}: ${Object.keys(result.paths).length} animated of ${result.objects}, ${errors.length} page errors`);
  await context.close();
}
await browser.close();
