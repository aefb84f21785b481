#!/bin/bash
# A DDS-Security (SROS2) keystore with one enclave, by hand with openssl: what sros2's
# `ros2 security create_keystore` and `create_enclave` write (docs/deployment.md).
#   scripts/make_keystore.sh KEYSTORE DOMAIN_ID [ENCLAVE]   (default enclave: skypilot)
set -euo pipefail
KS=${1:?usage: make_keystore.sh KEYSTORE DOMAIN_ID [ENCLAVE]}; DOMAIN=${2:?domain id}; ENCLAVE=${3:-skypilot}
mkdir -p "$KS/public" "$KS/private" "$KS/enclaves/$ENCLAVE"
cd "$KS"
# one CA for identities and permissions (sros2's default layout: public/ca.cert.pem, private/ca.key.pem)
openssl ecparam -name prime256v1 -genkey -noout -out private/ca.key.pem
openssl req -new -x509 -sha256 -days 3650 -key private/ca.key.pem -out public/ca.cert.pem -subj "/CN=skypilot_ca"
cp public/ca.cert.pem public/identity_ca.cert.pem; cp public/ca.cert.pem public/permissions_ca.cert.pem
cp private/ca.key.pem private/identity_ca.key.pem; cp private/ca.key.pem private/permissions_ca.key.pem
# governance: discovery, liveliness and data encrypted, unauthenticated participants refused
cat > enclaves/governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules><domain_rule>
    <domains><id>$DOMAIN</id></domains>
    <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
    <enable_join_access_control>true</enable_join_access_control>
    <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
    <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
    <rtps_protection_kind>SIGN</rtps_protection_kind>
    <topic_access_rules><topic_rule>
      <topic_expression>*</topic_expression>
      <enable_discovery_protection>true</enable_discovery_protection>
      <enable_liveliness_protection>true</enable_liveliness_protection>
      <enable_read_access_control>true</enable_read_access_control>
      <enable_write_access_control>true</enable_write_access_control>
      <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
      <data_protection_kind>ENCRYPT</data_protection_kind>
    </topic_rule></topic_access_rules>
  </domain_rule></domain_access_rules>
</dds>
XML
openssl smime -sign -text -in enclaves/governance.xml -out enclaves/governance.p7s \
  -signer public/permissions_ca.cert.pem -inkey private/permissions_ca.key.pem
# the enclave: its identity (key + certificate signed by the identity CA) and its permissions
E=enclaves/$ENCLAVE
openssl ecparam -name prime256v1 -genkey -noout -out $E/key.pem
openssl req -new -sha256 -key $E/key.pem -out $E/req.csr -subj "/CN=$ENCLAVE"
openssl x509 -req -sha256 -days 3650 -in $E/req.csr -CA public/identity_ca.cert.pem \
  -CAkey private/identity_ca.key.pem -CAcreateserial -out $E/cert.pem
cat > $E/permissions.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions><grant name="/$ENCLAVE">
    <subject_name>CN=$ENCLAVE</subject_name>
    <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
    <allow_rule>
      <domains><id>$DOMAIN</id></domains>
      <publish><topics><topic>*</topic></topics></publish>
      <subscribe><topics><topic>*</topic></topics></subscribe>
    </allow_rule>
    <default>DENY</default>
  </grant></permissions>
</dds>
XML
openssl smime -sign -text -in $E/permissions.xml -out $E/permissions.p7s \
  -signer public/permissions_ca.cert.pem -inkey private/permissions_ca.key.pem
cp public/identity_ca.cert.pem public/permissions_ca.cert.pem $E/
cp enclaves/governance.p7s $E/
rm -f $E/req.csr
echo "keystore $PWD, enclave /$ENCLAVE for domain $DOMAIN"
