# Sourced by .ci/run: Debian's Chromium for the browser tests (Playwright drives it; no browser
# download). Installs the package when it is missing and exports UPSETLAB_REQUIRE_BROWSER=1, so
# the browser tests fail instead of skipping when it cannot be had.
if ! command -v chromium >/dev/null 2>&1; then
    echo "browser.sh: installing Chromium (Debian package)" >&2
    export DEBIAN_FRONTEND=noninteractive
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
    $SUDO apt-get update -qq >/dev/null
    $SUDO apt-get install -y -qq chromium >/dev/null
fi
export UPSETLAB_CHROMIUM="$(command -v chromium)"
export UPSETLAB_REQUIRE_BROWSER=1
