// @vitest-environment happy-dom
/** Every draw against what it declares it reads (reads.ts), for the chapters at odd places in the registry. */
import { describeReads } from './reads';

describeReads(1);
