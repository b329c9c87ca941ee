// Times the pixelmatch npm package on the pairs written by `dvp_bench_golden --generate`.
// Same output format as dvp_bench_golden: tool pair mode median_ms mpx_per_s mismatched.
//   node pixelmatch_bench.mjs DIR [REPEAT]
import fs from 'node:fs';
import path from 'node:path';
import {PNG} from 'pngjs';
import pixelmatch from 'pixelmatch';

const [dir, repeatArg] = process.argv.slice(2);
if (!dir) {
    console.error('usage: node pixelmatch_bench.mjs DIR [REPEAT]');
    process.exit(2);
}
const repeat = Math.max(1, Number(repeatArg || 21));

function median(f, n) {
    const ms = [];
    for (let i = 0; i < n; i++) {
        const t0 = process.hrtime.bigint();
        f();
        ms.push(Number(process.hrtime.bigint() - t0) / 1e6);
    }
    ms.sort((a, b) => a - b);
    return ms[Math.floor(ms.length / 2)];
}

const read = file => PNG.sync.read(fs.readFileSync(file));

for (const size of ['1600x600', '4096x2160']) {
    const baseFile = path.join(dir, `${size}-base.png`);
    const base = read(baseFile);
    for (const kind of ['same', 'diff']) {
        const otherFile = path.join(dir, `${size}-${kind}.png`);
        const other = read(otherFile);
        const {width, height} = base;
        const pixels = width * height;
        const out = new Uint8Array(pixels * 4);
        let mismatched = -1;
        // Warm up the JIT before timing.
        for (let i = 0; i < 3; i++) pixelmatch(base.data, other.data, null, width, height, {threshold: 0.1});
        const line = (mode, ms) => console.log(
            `pixelmatch\t${size}-${kind}\t${mode}\t${ms.toFixed(3)}\t${(pixels / ms / 1000).toFixed(1)}\t${mismatched}`);
        line('compare', median(() => { mismatched = pixelmatch(base.data, other.data, null, width, height, {threshold: 0.1}); }, repeat));
        line('compare+diffimage', median(() => { mismatched = pixelmatch(base.data, other.data, out, width, height, {threshold: 0.1}); }, repeat));
        line('files', median(() => {
            const a = read(baseFile);
            const b = read(otherFile);
            mismatched = pixelmatch(a.data, b.data, null, width, height, {threshold: 0.1});
        }, Math.max(3, Math.floor(repeat / 4))));
    }
}
