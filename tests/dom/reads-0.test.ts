// @vitest-environment happy-dom
/** Every draw against what it declares it reads (reads.ts): every third chapter of the registry, from index 0. */
import { describeReads } from './reads';

describeReads(0);
