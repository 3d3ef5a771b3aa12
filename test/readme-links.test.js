// The README is the package's page: on the registry and in a user's
// node_modules/skelevo. Every image it shows and every page it links must
// therefore be a file the tarball ships, or an absolute URL. The project has
// no public repository URL yet (package.json has no `repository`), so its
// images are shipped, each named in package.json's `files`, and no other
// media is: docs/media holds far more than the README shows. The file list
// is npm's own (`npm pack --dry-run`), without the prepack build, which
// adds types/ only.
import { describe, it, expect, beforeAll } from 'vitest';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const NPM = process.platform === 'win32' ? 'npm.cmd' : 'npm';
const ABSOLUTE = /^[a-z][a-z0-9+.-]*:/i;

/**
 * The targets of a Markdown text's images and links (inline `![alt](src)`
 * and `[text](href)`, and `<img src>`), each once, in order.
 * @param {string} text
 */
function markdownTargets(text) {
  // code spans and fenced blocks show syntax, they link nothing
  const prose = text.replace(/^(`{3,})[^\n]*\n[\s\S]*?^\1/gm, '').replace(/`[^`\n]*`/g, '');
  const images = [...prose.matchAll(/!\[[^\]]*\]\(([^)\s]+)[^)]*\)/g), ...prose.matchAll(/<img\b[^>]*\bsrc="([^"]+)"/g)].map((m) => m[1]);
  const links = [...prose.matchAll(/(?<!!)\[[^\]]*\]\(([^)\s]+)[^)]*\)/g)].map((m) => m[1]);
  return { images: [...new Set(images)], links: [...new Set(links)] };
}

describe("the README's images and links, as the package ships it", () => {
  let shipped;
  let targets;
  beforeAll(() => {
    const [packed] = JSON.parse(execFileSync(NPM, ['pack', '--dry-run', '--json', '--ignore-scripts'], { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }));
    shipped = new Set(packed.files.map((f) => f.path));
    targets = markdownTargets(readFileSync(join(ROOT, 'README.md'), 'utf8'));
  });

  it('finds images and links in Markdown, and none in code', () => {
    expect(markdownTargets('![a](x.gif) [b](y.md#z) <img alt="c" src="w.png"> `![d](no.gif)`\n```md\n![e](no2.gif)\n```\n[f](https://e.org "t")')).toEqual({
      images: ['x.gif', 'w.png'], links: ['y.md#z', 'https://e.org'],
    });
  });

  it('shows only images the tarball ships (or absolute URLs)', () => {
    expect(targets.images.length).toBeGreaterThan(0);
    const local = targets.images.filter((src) => !ABSOLUTE.test(src));
    for (const src of local) expect(existsSync(join(ROOT, src)), `${src} is not in the checkout`).toBe(true);
    expect(local.filter((src) => !shipped.has(src))).toEqual([]);
  });

  it('links only pages the tarball ships (or absolute URLs)', () => {
    const local = targets.links.filter((href) => !ABSOLUTE.test(href) && !href.startsWith('#')).map((href) => href.split('#')[0]);
    expect(local.length).toBeGreaterThan(0);
    expect(local.filter((path) => !shipped.has(path))).toEqual([]);
  });

  it('ships no media the README does not show: the tarball stays small', () => {
    const media = [...shipped].filter((f) => /\.(gif|png|jpe?g|webp|svg|mp4)$/i.test(f) && !f.startsWith('studio/'));
    expect(media.sort()).toEqual(targets.images.filter((src) => !ABSOLUTE.test(src)).sort());
  });
});
