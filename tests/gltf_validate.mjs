// Runs the Khronos glTF-Validator (npm package gltf-validator) on one .gltf or .glb file and
// prints its JSON report on stdout. Exit status: 0 when the report has no errors, 1 when it
// has errors, 2 when the validator or the file cannot be read (message on stderr).
//
//   node tests/gltf_validate.mjs [--validator-dir DIR] FILE
//
// DIR is the folder whose node_modules holds gltf-validator (scripts/setup.sh installs it
// into <build>/gltf-validator); without the flag, $MOTEX_VALIDATOR_DIR, then build/gltf-validator.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

function fail(message) {
    process.stderr.write(`gltf_validate: ${message}\n`);
    process.exit(2);
}

function parse_arguments(argv) {
    let validator_dir = process.env.MOTEX_VALIDATOR_DIR || '';
    const files = [];
    for (let i = 0; i < argv.length; ++i) {
        if (argv[i] === '--validator-dir') {
            if (i + 1 >= argv.length) fail('expected a folder after --validator-dir');
            validator_dir = argv[++i];
        } else {
            files.push(argv[i]);
        }
    }
    if (files.length !== 1) fail('usage: node gltf_validate.mjs [--validator-dir DIR] FILE');
    if (!validator_dir) {
        const here = path.dirname(fileURLToPath(import.meta.url));
        validator_dir = path.join(here, '..', 'build', 'gltf-validator');
    }
    return { validator_dir, file: files[0] };
}

function load_validator(validator_dir) {
    const package_json = path.join(validator_dir, 'node_modules', 'gltf-validator', 'package.json');
    if (!fs.existsSync(package_json)) {
        fail(`the Khronos validator is not installed: ${package_json} is missing ` +
             '(run scripts/setup.sh <build dir>)');
    }
    const require = createRequire(path.join(path.resolve(validator_dir), 'index.js'));
    return require('gltf-validator');
}

const { validator_dir, file } = parse_arguments(process.argv.slice(2));
const validator = load_validator(validator_dir);

let bytes;
try {
    bytes = new Uint8Array(fs.readFileSync(file));
} catch (error) {
    fail(`cannot read ${file}: ${error.message}`);
}

// External buffers and images resolve relative to the asset, as a viewer would load them.
const read_external = (uri) => new Promise((resolve, reject) => {
    const resolved = path.resolve(path.dirname(file), decodeURIComponent(uri));
    fs.readFile(resolved, (error, data) => (error ? reject(error.toString()) : resolve(new Uint8Array(data))));
});

try {
    const report = await validator.validateBytes(bytes, {
        uri: path.basename(file),
        maxIssues: 0,
        writeTimestamp: false,
        externalResourceFunction: read_external,
    });
    process.stdout.write(JSON.stringify(report, null, 2) + '\n');
    process.exit(report.issues.numErrors > 0 ? 1 : 0);
} catch (error) {
    fail(`the validator could not read ${file}: ${error}`);
}
