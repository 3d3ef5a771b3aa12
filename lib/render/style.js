// How a frame looks. Every colour and size here can be overridden per call.

/**
 * @typedef {object} RenderStyle  colours are CSS colours; sizes as noted
 * @property {string} background
 * @property {string} ground
 * @property {string} groundLine
 * @property {string} obstacle   stumps and other obstacles on the terrain
 * @property {string} marks
 * @property {string} startLine
 * @property {string} goal
 * @property {string} bone
 * @property {string} boneOutline
 * @property {string} [boneFar]     the far limb of a mirrored pair (drawn behind the body, darker)
 * @property {string} joint
 * @property {string} jointOutline
 * @property {string} head
 * @property {string} headContact
 * @property {string} headOutline
 * @property {string} text
 * @property {string} overlay
 * @property {string} font
 * @property {number} viewHeight   metres of world shown from top to bottom, at least
 * @property {number} groundShare  share of the image height below the ground line
 * @property {number} cameraLag    seconds the camera takes to catch up with the creature
 * @property {boolean} labels      draw the overlay and the distance labels
 * @property {number} [creatureViews]  the view is at least this many times the creature's size tall (2.2)
 * @property {boolean} [scenery]  draw sky, ground, marks and lines (true); false: the creature alone on the background colour (a sprite)
 * @property {boolean} [fitMotion]  scale and place the view so that the creature is whole in every frame (sprite sheets)
 * @property {number} [textSize]   px of the distance labels (the overlay's is 15% larger); unset: from the image height
 */

/** @type {Readonly<RenderStyle>} */
export const DEFAULT_STYLE = Object.freeze({
  background: '#eef3f8',
  ground: '#c9b79c',
  groundLine: '#7a6a55',
  obstacle: '#8c6239',
  marks: '#8a7a63',
  startLine: '#9aa5b1',
  goal: '#2e9e44',
  bone: '#4a6fa5',
  boneOutline: '#1f3556',
  boneFar: '#2c4a78',
  joint: '#f2f5f9',
  jointOutline: '#1f3556',
  head: '#f0b429',
  headContact: '#d64545',
  headOutline: '#7a4d00',
  text: '#1c2733',
  overlay: 'rgba(255, 255, 255, 0.82)',
  font: 'sans-serif',
  /** metres of world shown from top to bottom, at least; grows with the creature */
  viewHeight: 3,
  /** share of the image height below the ground line */
  groundShare: 0.22,
  /** seconds the camera takes to catch up with the creature (exponential smoothing) */
  cameraLag: 0.4,
  /** draw the overlay and the distance labels (tests of pure geometry turn text off) */
  labels: true,
});
