import { describeAdapter } from './conformance.js';
import { createEngine } from '../../adapters/planck.js';

describeAdapter('planck', createEngine);
