#!/usr/bin/env bash
# Makes a test PKI for a secure LF domain (DDS Security, docs/deployment.md): an identity CA and a
# permissions CA, the governance document (every topic encrypted, no unauthenticated participant,
# read and write access controlled), and per participant a certificate, its key and its
# permissions document, signed by the permissions CA. For tests and trials: a real deployment keeps
# its CA keys off the fleet's hosts.
#   scripts/make_dds_certs.sh DIR NAME:ROLE [NAME:ROLE ...]
# ROLE says what the participant may publish and subscribe to:
#   server  publishes lf/plan and lf/heartbeat, subscribes to lf/robot_state
#   agent   publishes lf/robot_state and lf/command, subscribes to lf/plan, lf/pose,
#           lf/robot_state and lf/heartbeat
#   sim     (the robots and motion capture) publishes lf/pose, subscribes to lf/command, lf/plan
#           and lf/robot_state
#   player  (lf-play-plan) publishes lf/plan, subscribes to lf/robot_state
# Writes DIR/identity_ca.{pem,key}, DIR/permissions_ca.{pem,key}, DIR/governance.{xml,p7s} and
# DIR/NAME.{pem,key}, DIR/NAME_permissions.{xml,p7s}; an existing CA in DIR is reused, so that
# participants can be added later. Environment: LF_DDS_DOMAINS (the domain ids the documents
# allow, "MIN-MAX", default 0-230: Cyclone DDS refuses a governance document with ids above 230), LF_DDS_DAYS (validity, default 3650).
# Exit 2 for bad usage (one line naming the argument), 3 when openssl fails.
set -euo pipefail

usage() {
  echo "make_dds_certs: $1 (usage: scripts/make_dds_certs.sh DIR NAME:ROLE [NAME:ROLE ...])" >&2
  exit 2
}

[[ $# -ge 2 ]] || usage "expected a directory and at least one NAME:ROLE"
dir="$1"
shift
domains="${LF_DDS_DOMAINS:-0-230}"
days="${LF_DDS_DAYS:-3650}"
[[ "$domains" =~ ^([0-9]+)-([0-9]+)$ ]] || usage "LF_DDS_DOMAINS: expected MIN-MAX, got '$domains'"
domain_min="${BASH_REMATCH[1]}"
domain_max="${BASH_REMATCH[2]}"
(( domain_min <= domain_max && domain_max <= 230 )) ||
  usage "LF_DDS_DOMAINS: expected 0 <= MIN <= MAX <= 230 (Cyclone DDS's limit for these documents), got '$domains'"
[[ "$days" =~ ^[1-9][0-9]*$ ]] || usage "LF_DDS_DAYS: expected a positive number of days, got '$days'"
for entry in "$@"; do
  [[ "$entry" =~ ^[A-Za-z0-9_.-]{1,64}:(server|agent|sim|player)$ ]] ||
    usage "'$entry': expected NAME:ROLE, NAME of letters, digits and _ . - and ROLE one of server, agent, sim, player"
done
command -v openssl >/dev/null || { echo "make_dds_certs: openssl is not installed" >&2; exit 3; }
mkdir -p "$dir"

run_openssl() {
  if ! output=$(openssl "$@" 2>&1); then
    echo "make_dds_certs: openssl $1 failed: $output" >&2
    exit 3
  fi
}

# ca NAME: a self-signed EC (P-256) CA, unless DIR/NAME.pem exists.
ca() {
  [[ -f "$dir/$1.pem" && -f "$dir/$1.key" ]] && return
  run_openssl ecparam -name prime256v1 -genkey -noout -out "$dir/$1.key"
  run_openssl req -x509 -new -key "$dir/$1.key" -sha256 -days "$days" \
    -subj "/O=LF fleet/CN=LF $1" -out "$dir/$1.pem"
}

# sign DOCUMENT: DOCUMENT.xml signed by the permissions CA into DOCUMENT.p7s (S/MIME, as the DDS
# Security specification has it).
sign() {
  run_openssl smime -sign -in "$dir/$1.xml" -text -out "$dir/$1.p7s" \
    -signer "$dir/permissions_ca.pem" -inkey "$dir/permissions_ca.key"
}

domains_xml="<domains><id_range><min>$domain_min</min><max>$domain_max</max></id_range></domains>"

governance() {
  cat >"$dir/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains_xml
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  sign governance
}

# topics_of ROLE publish|subscribe: the role's topics, one <topic> each.
topics_of() {
  local list
  case "$1:$2" in
    server:publish) list="lf/plan lf/heartbeat" ;;
    server:subscribe) list="lf/robot_state" ;;
    agent:publish) list="lf/robot_state lf/command" ;;
    agent:subscribe) list="lf/plan lf/pose lf/robot_state lf/heartbeat" ;;
    sim:publish) list="lf/pose" ;;
    sim:subscribe) list="lf/command lf/plan lf/robot_state" ;;
    player:publish) list="lf/plan" ;;
    player:subscribe) list="lf/robot_state" ;;
  esac
  for topic in $list; do printf '<topic>%s</topic>' "$topic"; done
}

# participant NAME ROLE: its key, its certificate from the identity CA, its permissions.
participant() {
  local name="$1" role="$2" subject="/O=LF fleet/CN=$1"
  run_openssl ecparam -name prime256v1 -genkey -noout -out "$dir/$name.key"
  run_openssl req -new -key "$dir/$name.key" -subj "$subject" -out "$dir/$name.csr"
  run_openssl x509 -req -in "$dir/$name.csr" -CA "$dir/identity_ca.pem" \
    -CAkey "$dir/identity_ca.key" -CAcreateserial -sha256 -days "$days" -out "$dir/$name.pem"
  rm -f "$dir/$name.csr"
  local not_before not_after
  not_before=$(date -u +%Y-%m-%dT%H:%M:%S)
  not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
  cat >"$dir/${name}_permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>CN=$name,O=LF fleet</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        $domains_xml
        <publish><topics>$(topics_of "$role" publish)</topics></publish>
        <subscribe><topics>$(topics_of "$role" subscribe)</topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "${name}_permissions"
}

ca identity_ca
ca permissions_ca
governance
for entry in "$@"; do
  participant "${entry%%:*}" "${entry##*:}"
  echo "make_dds_certs: $dir/${entry%%:*}.{pem,key} and ${entry%%:*}_permissions.p7s (${entry##*:})"
done
chmod 600 "$dir"/*.key
