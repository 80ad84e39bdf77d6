#!/usr/bin/env node
// Runs the Khronos glTF-Validator on each .gltf/.glb given, loading external buffers and
// images from beside the file. Prints one summary line per file
//   <file>: errors <n> warnings <n> infos <n> hints <n>
// followed by every issue, and exits 1 if any file has an error (2 on bad usage or a file
// the validator cannot read), 0 otherwise. Used by tests/surfaces/gltf_validator_test.cpp.
'use strict';

const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const severities = ['error', 'warning', 'info', 'hint'];

async function validateFile(file) {
  const data = fs.readFileSync(file);
  const directory = path.dirname(path.resolve(file));
  const report = await validator.validateBytes(new Uint8Array(data), {
    uri: path.basename(file),
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: (uri) =>
      fs.promises.readFile(path.resolve(directory, decodeURIComponent(uri))).then(
        (bytes) => new Uint8Array(bytes)),
  });
  const issues = report.issues;
  console.log(`${file}: errors ${issues.numErrors} warnings ${issues.numWarnings} ` +
              `infos ${issues.numInfos} hints ${issues.numHints}`);
  for (const message of issues.messages) {
    console.log(`  ${severities[message.severity] || message.severity} ${message.code} ` +
                `${message.pointer || ''}: ${message.message}`);
  }
  return issues.numErrors;
}

async function main(files) {
  if (files.length === 0) {
    console.error('usage: validate.js <file.gltf|file.glb>...');
    return 2;
  }
  let errors = 0;
  for (const file of files) {
    try {
      errors += await validateFile(file);
    } catch (error) {
      console.error(`${file}: cannot validate: ${error}`);
      return 2;
    }
  }
  return errors > 0 ? 1 : 0;
}

main(process.argv.slice(2)).then((code) => process.exit(code));
