#!/usr/bin/env bash
cd /tmp/p1
until [ -f laneT3.done ]; do sleep 15; done
/tmp/anyact_pp lam probe --lam t1s2_3 --data arm7.h5 arm6.h5 hand.h5 nav.h5 --folds 5 --threads 1 --policy > cvT3.txt 2> cvT3.err
touch cvT3.done
