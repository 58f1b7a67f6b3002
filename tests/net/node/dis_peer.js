// The independent side of PhEagle's DIS test: the npm package open-dis
// (1.3.x) decodes Entity State PDUs PhEagle wrote, and encodes PDUs for
// PhEagle to read. Fields travel as JSON with the names below, the same
// for DIS v6 and v7 (the C++ test, tests/net/dis_open_dis_test.cpp, reads
// and writes this JSON).
//   node dis_peer.js decode PDU.bin          -> JSON on stdout
//   node dis_peer.js encode FIELDS.json OUT.bin
'use strict';
const fs = require('fs');
const path = require('path');
const modules = path.join(__dirname, 'node_modules', 'open-dis');
// One version per process: each bundle assigns the implicit global `dis` and
// its classes look each other up through it at run time, so loading both
// makes the v6 classes build v7 records.
const openDis = (version) => require(version === 7 ? path.join(modules, 'dist', 'dis7.min.js') : modules);

// The two bundles name a few record fields differently.
const names = (v7) => ({
  type: ['entityKind', 'domain', 'country', 'category', 'subcategory', v7 ? 'specific' : 'spec', 'extra'],
  site: v7 ? 'siteID' : 'site',
  application: v7 ? 'applicationID' : 'application',
  entity: v7 ? 'entityID' : 'entity',
});
const xyz = (v) => [v.x, v.y, v.z];

function toJson(p) {
  const v7 = p.protocolVersion === 7;
  const n = names(v7);
  const dr = p.deadReckoningParameters;
  return {
    protocol_version: p.protocolVersion,
    exercise_id: p.exerciseID,
    pdu_type: p.pduType,
    protocol_family: p.protocolFamily,
    timestamp: p.timestamp >>> 0,
    length: v7 ? p.length : p.pduLength,
    pdu_status: v7 ? p.pduStatus : 0,
    site: p.entityID[n.site],
    application: p.entityID[n.application],
    entity: p.entityID[n.entity],
    force_id: p.forceId,
    articulation_count: v7 ? p.numberOfVariableParameters : p.numberOfArticulationParameters,
    entity_type: n.type.map((k) => p.entityType[k]),
    alternative_entity_type: n.type.map((k) => p.alternativeEntityType[k]),
    velocity_ecef_mps: xyz(p.entityLinearVelocity),
    location_ecef_m: xyz(p.entityLocation),
    psi_rad: p.entityOrientation.psi,
    theta_rad: p.entityOrientation.theta,
    phi_rad: p.entityOrientation.phi,
    appearance: p.entityAppearance >>> 0,
    dr_algorithm: dr.deadReckoningAlgorithm,
    dr_other: Array.from(v7 ? dr.parameters : dr.otherParameters),
    dr_acceleration_ecef_mps2: xyz(dr.entityLinearAcceleration),
    dr_angular_velocity_body_radps: xyz(dr.entityAngularVelocity),
    marking_charset: p.marking.characterSet,
    marking: Array.from(p.marking.characters, (c) => c || 0),
    capabilities: p.capabilities >>> 0,
  };
}

function fromJson(j) {
  const v7 = j.protocol_version === 7;
  const n = names(v7);
  const lib = openDis(j.protocol_version);
  const p = new lib.EntityStatePdu();
  const setXyz = (v, a) => { v.x = a[0]; v.y = a[1]; v.z = a[2]; };
  p.protocolVersion = j.protocol_version;
  p.exerciseID = j.exercise_id;
  p.timestamp = j.timestamp;
  if (v7) { p.length = 144; p.pduStatus = j.pdu_status; } else { p.pduLength = 144; }  // open-dis leaves it 0
  p.entityID[n.site] = j.site;
  p.entityID[n.application] = j.application;
  p.entityID[n.entity] = j.entity;
  p.forceId = j.force_id;
  n.type.forEach((k, i) => { p.entityType[k] = j.entity_type[i]; p.alternativeEntityType[k] = j.alternative_entity_type[i]; });
  setXyz(p.entityLinearVelocity, j.velocity_ecef_mps);
  setXyz(p.entityLocation, j.location_ecef_m);
  p.entityOrientation.psi = j.psi_rad;
  p.entityOrientation.theta = j.theta_rad;
  p.entityOrientation.phi = j.phi_rad;
  p.entityAppearance = j.appearance;
  const dr = p.deadReckoningParameters;
  dr.deadReckoningAlgorithm = j.dr_algorithm;
  if (v7) dr.parameters = j.dr_other.slice(); else dr.otherParameters = j.dr_other.slice();
  setXyz(dr.entityLinearAcceleration, j.dr_acceleration_ecef_mps2);
  setXyz(dr.entityAngularVelocity, j.dr_angular_velocity_body_radps);
  p.marking.characterSet = j.marking_charset;
  p.marking.characters = j.marking.slice();
  p.capabilities = j.capabilities;
  const os = new lib.OutputStream(new ArrayBuffer(1500));
  p.encodeToBinary(os);
  return Buffer.from(os.toByteArray());
}

const [cmd, a, b] = process.argv.slice(2);
if (cmd === 'decode') {
  const buf = fs.readFileSync(a);
  const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength);  // PduFactory needs an ArrayBuffer
  const lib = openDis(buf[0]);
  const pdu = new lib.PduFactory().createPdu(ab);
  process.stdout.write(JSON.stringify(toJson(pdu)) + '\n');
} else if (cmd === 'encode') {
  fs.writeFileSync(b, fromJson(JSON.parse(fs.readFileSync(a, 'utf8'))));
} else {
  process.stderr.write('usage: dis_peer.js decode PDU.bin | encode FIELDS.json OUT.bin\n');
  process.exit(2);
}
