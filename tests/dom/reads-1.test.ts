// @vitest-environment happy-dom
/** Every draw against what it declares it reads (reads.ts): every third chapter of the registry, from index 1. */
import { describeReads } from './reads';

describeReads(1);
