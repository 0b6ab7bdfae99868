#!/bin/sh
# libOpenImageIO (and its 258 dependencies) is loaded only when a command needs it
# (src/io/oiio_loader.h): the binary does not link it; a zip-EXR render without a preview,
# and info, comp and diff of zip EXRs never load the module; a PNG preview or a dwab EXR
# does; and a missing module is an error naming the file.
# Usage: openimageio_on_demand.sh PASSFORGE OUTDIR
set -u
pf=$1 out=$2
rm -rf "$out" && mkdir -p "$out" || exit 1
failures=0
check() {  # check NAME CONDITION-EXIT-STATUS
  if [ "$2" -eq 0 ]; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi
}
loads() {  # loads LOGFILE: did the process load the module?
  grep -q "file=.*libpassforge_oiio.so" "$1"
}
render() {  # render NAME ARGS...: small render, the loader's log in $out/NAME.log
  name=$1; shift
  LD_DEBUG=files "$pf" render examples/cornell.json --resolution 16x12 --samples 1 --quiet \
    -o "$out/$name.exr" "$@" 2> "$out/$name.log"
}

readelf -d "$pf" | grep NEEDED > "$out/needed.txt"
grep -q "libOpenImageIO_Util" "$out/needed.txt"
check "passforge links libOpenImageIO_Util" $?
! grep -q "libOpenImageIO\.so" "$out/needed.txt"
check "passforge does not link libOpenImageIO" $?

render zip --preview none
check "a zip render without preview succeeds" $?
! loads "$out/zip.log" && ! grep -q "file=libOpenImageIO.so" "$out/zip.log"
check "a zip render without preview loads neither the module nor libOpenImageIO" $?

render png --preview "$out/png.png"
check "a render with a PNG preview succeeds" $?
loads "$out/png.log" && test -s "$out/png.png"
check "a PNG preview loads the module and is written" $?

render dwab --preview none --set outputs.compression=dwab
check "a dwab render succeeds" $?
loads "$out/dwab.log"
check "a dwab EXR (OpenImageIO's writer) loads the module" $?

# The header comes from OpenEXRCore, zip pixels too: no OpenImageIO for these.
render zip2 --preview none --set options.samples=2
LD_DEBUG=files "$pf" info "$out/zip.exr" > /dev/null 2> "$out/info.log"
check "info of a zip EXR succeeds" $?
! loads "$out/info.log"
check "info of a zip EXR does not load the module" $?
LD_DEBUG=files "$pf" comp "$out/zip.exr" -q -o "$out/comp.exr" 2> "$out/comp.log"
check "comp of a zip EXR succeeds" $?
! loads "$out/comp.log"
check "comp of a zip EXR does not load the module" $?
LD_DEBUG=files "$pf" diff "$out/zip.exr" "$out/zip2.exr" -q 2> "$out/diff.log"
status=$?
test "$status" -le 2
check "diff of two zip EXRs runs (exit $status)" $?
! loads "$out/diff.log"
check "diff of two zip EXRs does not load the module" $?
LD_DEBUG=files "$pf" diff "$out/zip.exr" "$out/dwab.exr" -q 2> "$out/diff-dwab.log"
loads "$out/diff-dwab.log"
check "diff against a dwab EXR (OpenImageIO's reader) loads the module" $?

PASSFORGE_OIIO_MODULE="$out/no-such-module.so" "$pf" render examples/cornell.json \
  --resolution 16x12 --samples 1 --quiet -o "$out/missing.exr" > "$out/missing.log" 2>&1
status=$?
test "$status" -eq 1
check "a missing module exits 1 (got $status)" $?
grep -q "cannot load passforge's OpenImageIO module" "$out/missing.log" &&
  grep -q "no-such-module.so: no such file" "$out/missing.log"
check "the error names the file tried" $?
test ! -e "$out/missing.png" && ! ls -a "$out" | grep -q "tmp"
check "no preview and no temporary file is left" $?

cat "$out/missing.log"
echo "$failures failure(s)"
test "$failures" -eq 0
