// Debian's Chromium, driven by playwright-core, started the way this
// workplace's machines need: as root (no sandbox), with no GPU, and with
// its background networking off (the closed network refuses it, loudly).
import { CHROMIUM } from './requirements.js';

export async function launchChromium() {
  const { chromium } = await import('playwright-core');
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}
