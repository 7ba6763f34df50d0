#!/bin/sh
# Make what the secured setup needs and must never be committed: a certificate authority, a
# router's and a client's certificate signed by it (mutual TLS), and a user:password file with a
# random password for each of zenav's identities (Zenoh's usrpwd dictionary).
#
#   deploy/secure/make-certs.sh [DIR] [HOST ...]
#
# DIR (default: deploy/secure/certs, which git ignores) gets ca.pem, ca.key, router.pem,
# router.key, client.pem, client.key and credentials.txt; the keys and the credentials are
# readable by their owner alone. The router's certificate names localhost, 127.0.0.1 and each
# HOST (the laptop's name or address, as the robot connects to it). Copy ca.pem, client.pem,
# client.key and credentials.txt to every machine; router.pem and router.key to the routers';
# keep ca.key off the robot. Needs openssl.
set -eu

DIR=${1:-$(dirname "$0")/certs}
[ $# -gt 0 ] && shift
DAYS=825
IDENTITIES="router map global-planner local-apf robot-bridge cli"

mkdir -p "$DIR"
cd "$DIR"
umask 077

alt="DNS:localhost,IP:127.0.0.1"
for host in "$@"; do
    case $host in
        *[!0-9.]*) alt="$alt,DNS:$host" ;;
        *) alt="$alt,IP:$host" ;;
    esac
done

openssl req -x509 -newkey rsa:2048 -nodes -days "$DAYS" -subj "/CN=zenav CA" \
    -keyout ca.key -out ca.pem \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign" \
    2>/dev/null

# sign NAME CN SAN: NAME.key and NAME.pem, for a server and a client alike (a router both
# listens and connects to another router)
sign() {
    openssl req -newkey rsa:2048 -nodes -subj "/CN=$2" -keyout "$1.key" -out "$1.csr" 2>/dev/null
    printf '%s\n' "basicConstraints=critical,CA:FALSE" \
        "keyUsage=critical,digitalSignature,keyEncipherment" \
        "extendedKeyUsage=serverAuth,clientAuth" "subjectAltName=$3" > "$1.ext"
    openssl x509 -req -in "$1.csr" -CA ca.pem -CAkey ca.key -CAcreateserial -days "$DAYS" \
        -extfile "$1.ext" -out "$1.pem" 2>/dev/null
    rm "$1.csr" "$1.ext"
}
sign router zenav-router "$alt"
sign client zenav-client "DNS:zenav-client"
rm -f ca.srl

: > credentials.txt
for name in $IDENTITIES; do
    printf '%s:%s\n' "$name" "$(openssl rand -hex 16)" >> credentials.txt
done
chmod 644 ca.pem router.pem client.pem
echo "wrote $(pwd): ca.pem, router.pem/.key, client.pem/.key, credentials.txt ($IDENTITIES)"
