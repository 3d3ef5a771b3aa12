// gifenc ships no declarations: the part of it skelevo uses (GIFEncoder),
// so that its import is typed rather than an implicit any. Node imports the
// CommonJS build as a default export, bundlers the ES build with named ones.
declare module 'gifenc' {
  export interface FrameOptions {
    palette?: number[][] | null;
    first?: boolean;
    transparent?: boolean;
    transparentIndex?: number;
    delay?: number;
    repeat?: number;
    colorDepth?: number;
    dispose?: number;
  }
  export interface Encoder {
    writeFrame(index: Uint8Array, width: number, height: number, options?: FrameOptions): void;
    finish(): void;
    bytes(): Uint8Array;
    bytesView(): Uint8Array;
    reset(): void;
  }
  export type GIFEncoderFunction = (options?: { auto?: boolean, initialCapacity?: number }) => Encoder;
  /** the ES build's (bundlers, vitest); Node's import of the CommonJS build has the default only */
  export const GIFEncoder: GIFEncoderFunction | undefined;
  /** the CommonJS build's exports, as Node imports them */
  const gifenc: { GIFEncoder: GIFEncoderFunction };
  export default gifenc;
}
