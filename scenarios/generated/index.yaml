seed: 0
count: 200
scenarios:
- file: gen000_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen001_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen002_room_00_static.yaml
  map: ../../maps/generated/room_00.yaml
  kind: static
  obstacles: 0
- file: gen003_room_00_dynamic.yaml
  map: ../../maps/generated/room_00.yaml
  kind: dynamic
  obstacles: 1
- file: gen004_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen005_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen006_room_00_standing.yaml
  map: ../../maps/generated/room_00.yaml
  kind: standing
  obstacles: 2
- file: gen007_room_00_dynamic.yaml
  map: ../../maps/generated/room_00.yaml
  kind: dynamic
  obstacles: 2
- file: gen008_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen009_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen010_room_00_static.yaml
  map: ../../maps/generated/room_00.yaml
  kind: static
  obstacles: 0
- file: gen011_room_01_dynamic.yaml
  map: ../../maps/generated/room_01.yaml
  kind: dynamic
  obstacles: 1
- file: gen012_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen013_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen014_room_01_standing.yaml
  map: ../../maps/generated/room_01.yaml
  kind: standing
  obstacles: 1
- file: gen015_room_01_dynamic.yaml
  map: ../../maps/generated/room_01.yaml
  kind: dynamic
  obstacles: 1
- file: gen016_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen017_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen018_room_01_static.yaml
  map: ../../maps/generated/room_01.yaml
  kind: static
  obstacles: 0
- file: gen019_room_01_dynamic.yaml
  map: ../../maps/generated/room_01.yaml
  kind: dynamic
  obstacles: 1
- file: gen020_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 3
- file: gen021_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen022_room_02_standing.yaml
  map: ../../maps/generated/room_02.yaml
  kind: standing
  obstacles: 3
- file: gen023_room_02_dynamic.yaml
  map: ../../maps/generated/room_02.yaml
  kind: dynamic
  obstacles: 1
- file: gen024_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen025_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen026_room_02_static.yaml
  map: ../../maps/generated/room_02.yaml
  kind: static
  obstacles: 0
- file: gen027_room_02_dynamic.yaml
  map: ../../maps/generated/room_02.yaml
  kind: dynamic
  obstacles: 1
- file: gen028_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen029_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen030_room_02_standing.yaml
  map: ../../maps/generated/room_02.yaml
  kind: standing
  obstacles: 2
- file: gen031_room_03_dynamic.yaml
  map: ../../maps/generated/room_03.yaml
  kind: dynamic
  obstacles: 2
- file: gen032_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen033_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen034_room_03_static.yaml
  map: ../../maps/generated/room_03.yaml
  kind: static
  obstacles: 0
- file: gen035_room_03_dynamic.yaml
  map: ../../maps/generated/room_03.yaml
  kind: dynamic
  obstacles: 1
- file: gen036_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen037_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen038_room_03_standing.yaml
  map: ../../maps/generated/room_03.yaml
  kind: standing
  obstacles: 2
- file: gen039_room_03_dynamic.yaml
  map: ../../maps/generated/room_03.yaml
  kind: dynamic
  obstacles: 1
- file: gen040_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen041_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen042_room_04_static.yaml
  map: ../../maps/generated/room_04.yaml
  kind: static
  obstacles: 0
- file: gen043_room_04_dynamic.yaml
  map: ../../maps/generated/room_04.yaml
  kind: dynamic
  obstacles: 1
- file: gen044_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen045_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen046_room_04_standing.yaml
  map: ../../maps/generated/room_04.yaml
  kind: standing
  obstacles: 1
- file: gen047_room_04_dynamic.yaml
  map: ../../maps/generated/room_04.yaml
  kind: dynamic
  obstacles: 2
- file: gen048_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen049_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen050_room_04_static.yaml
  map: ../../maps/generated/room_04.yaml
  kind: static
  obstacles: 0
- file: gen051_room_05_dynamic.yaml
  map: ../../maps/generated/room_05.yaml
  kind: dynamic
  obstacles: 1
- file: gen052_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen053_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen054_room_05_standing.yaml
  map: ../../maps/generated/room_05.yaml
  kind: standing
  obstacles: 2
- file: gen055_room_05_dynamic.yaml
  map: ../../maps/generated/room_05.yaml
  kind: dynamic
  obstacles: 1
- file: gen056_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen057_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen058_room_05_static.yaml
  map: ../../maps/generated/room_05.yaml
  kind: static
  obstacles: 0
- file: gen059_room_05_dynamic.yaml
  map: ../../maps/generated/room_05.yaml
  kind: dynamic
  obstacles: 1
- file: gen060_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 1
- file: gen061_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen062_room_06_standing.yaml
  map: ../../maps/generated/room_06.yaml
  kind: standing
  obstacles: 1
- file: gen063_room_06_dynamic.yaml
  map: ../../maps/generated/room_06.yaml
  kind: dynamic
  obstacles: 1
- file: gen064_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen065_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen066_room_06_static.yaml
  map: ../../maps/generated/room_06.yaml
  kind: static
  obstacles: 0
- file: gen067_room_06_dynamic.yaml
  map: ../../maps/generated/room_06.yaml
  kind: dynamic
  obstacles: 1
- file: gen068_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 1
- file: gen069_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen070_room_06_standing.yaml
  map: ../../maps/generated/room_06.yaml
  kind: standing
  obstacles: 2
- file: gen071_room_07_dynamic.yaml
  map: ../../maps/generated/room_07.yaml
  kind: dynamic
  obstacles: 2
- file: gen072_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen073_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen074_room_07_static.yaml
  map: ../../maps/generated/room_07.yaml
  kind: static
  obstacles: 0
- file: gen075_room_07_dynamic.yaml
  map: ../../maps/generated/room_07.yaml
  kind: dynamic
  obstacles: 2
- file: gen076_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 1
- file: gen077_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen078_room_07_standing.yaml
  map: ../../maps/generated/room_07.yaml
  kind: standing
  obstacles: 3
- file: gen079_room_07_dynamic.yaml
  map: ../../maps/generated/room_07.yaml
  kind: dynamic
  obstacles: 1
- file: gen080_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen081_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen082_room_08_static.yaml
  map: ../../maps/generated/room_08.yaml
  kind: static
  obstacles: 0
- file: gen083_room_08_dynamic.yaml
  map: ../../maps/generated/room_08.yaml
  kind: dynamic
  obstacles: 1
- file: gen084_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 1
- file: gen085_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen086_room_08_standing.yaml
  map: ../../maps/generated/room_08.yaml
  kind: standing
  obstacles: 2
- file: gen087_room_08_dynamic.yaml
  map: ../../maps/generated/room_08.yaml
  kind: dynamic
  obstacles: 1
- file: gen088_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen089_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen090_room_08_static.yaml
  map: ../../maps/generated/room_08.yaml
  kind: static
  obstacles: 0
- file: gen091_room_09_dynamic.yaml
  map: ../../maps/generated/room_09.yaml
  kind: dynamic
  obstacles: 1
- file: gen092_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 3
- file: gen093_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen094_room_09_standing.yaml
  map: ../../maps/generated/room_09.yaml
  kind: standing
  obstacles: 2
- file: gen095_room_09_dynamic.yaml
  map: ../../maps/generated/room_09.yaml
  kind: dynamic
  obstacles: 1
- file: gen096_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen097_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen098_room_09_static.yaml
  map: ../../maps/generated/room_09.yaml
  kind: static
  obstacles: 0
- file: gen099_room_09_dynamic.yaml
  map: ../../maps/generated/room_09.yaml
  kind: dynamic
  obstacles: 1
- file: gen100_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 3
- file: gen101_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen102_room_10_standing.yaml
  map: ../../maps/generated/room_10.yaml
  kind: standing
  obstacles: 1
- file: gen103_room_10_dynamic.yaml
  map: ../../maps/generated/room_10.yaml
  kind: dynamic
  obstacles: 1
- file: gen104_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen105_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen106_room_10_static.yaml
  map: ../../maps/generated/room_10.yaml
  kind: static
  obstacles: 0
- file: gen107_room_10_dynamic.yaml
  map: ../../maps/generated/room_10.yaml
  kind: dynamic
  obstacles: 1
- file: gen108_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 3
- file: gen109_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen110_room_10_standing.yaml
  map: ../../maps/generated/room_10.yaml
  kind: standing
  obstacles: 3
- file: gen111_room_11_dynamic.yaml
  map: ../../maps/generated/room_11.yaml
  kind: dynamic
  obstacles: 1
- file: gen112_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen113_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen114_room_11_static.yaml
  map: ../../maps/generated/room_11.yaml
  kind: static
  obstacles: 0
- file: gen115_room_11_dynamic.yaml
  map: ../../maps/generated/room_11.yaml
  kind: dynamic
  obstacles: 1
- file: gen116_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 1
- file: gen117_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen118_room_11_standing.yaml
  map: ../../maps/generated/room_11.yaml
  kind: standing
  obstacles: 2
- file: gen119_room_11_dynamic.yaml
  map: ../../maps/generated/room_11.yaml
  kind: dynamic
  obstacles: 1
- file: gen120_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen121_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen122_room_12_static.yaml
  map: ../../maps/generated/room_12.yaml
  kind: static
  obstacles: 0
- file: gen123_room_12_dynamic.yaml
  map: ../../maps/generated/room_12.yaml
  kind: dynamic
  obstacles: 1
- file: gen124_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen125_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen126_room_12_standing.yaml
  map: ../../maps/generated/room_12.yaml
  kind: standing
  obstacles: 2
- file: gen127_room_12_dynamic.yaml
  map: ../../maps/generated/room_12.yaml
  kind: dynamic
  obstacles: 1
- file: gen128_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen129_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen130_room_12_static.yaml
  map: ../../maps/generated/room_12.yaml
  kind: static
  obstacles: 0
- file: gen131_room_13_dynamic.yaml
  map: ../../maps/generated/room_13.yaml
  kind: dynamic
  obstacles: 2
- file: gen132_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 1
- file: gen133_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen134_room_13_standing.yaml
  map: ../../maps/generated/room_13.yaml
  kind: standing
  obstacles: 2
- file: gen135_room_13_dynamic.yaml
  map: ../../maps/generated/room_13.yaml
  kind: dynamic
  obstacles: 1
- file: gen136_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen137_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen138_room_13_static.yaml
  map: ../../maps/generated/room_13.yaml
  kind: static
  obstacles: 0
- file: gen139_room_13_dynamic.yaml
  map: ../../maps/generated/room_13.yaml
  kind: dynamic
  obstacles: 3
- file: gen140_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 1
- file: gen141_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen142_room_14_standing.yaml
  map: ../../maps/generated/room_14.yaml
  kind: standing
  obstacles: 1
- file: gen143_room_14_dynamic.yaml
  map: ../../maps/generated/room_14.yaml
  kind: dynamic
  obstacles: 1
- file: gen144_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen145_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen146_room_14_static.yaml
  map: ../../maps/generated/room_14.yaml
  kind: static
  obstacles: 0
- file: gen147_room_14_dynamic.yaml
  map: ../../maps/generated/room_14.yaml
  kind: dynamic
  obstacles: 1
- file: gen148_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen149_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen150_room_14_standing.yaml
  map: ../../maps/generated/room_14.yaml
  kind: standing
  obstacles: 2
- file: gen151_room_15_dynamic.yaml
  map: ../../maps/generated/room_15.yaml
  kind: dynamic
  obstacles: 3
- file: gen152_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen153_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen154_room_15_static.yaml
  map: ../../maps/generated/room_15.yaml
  kind: static
  obstacles: 0
- file: gen155_room_15_dynamic.yaml
  map: ../../maps/generated/room_15.yaml
  kind: dynamic
  obstacles: 1
- file: gen156_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen157_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen158_room_15_standing.yaml
  map: ../../maps/generated/room_15.yaml
  kind: standing
  obstacles: 3
- file: gen159_room_15_dynamic.yaml
  map: ../../maps/generated/room_15.yaml
  kind: dynamic
  obstacles: 1
- file: gen160_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen161_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 2
- file: gen162_room_16_static.yaml
  map: ../../maps/generated/room_16.yaml
  kind: static
  obstacles: 0
- file: gen163_room_16_dynamic.yaml
  map: ../../maps/generated/room_16.yaml
  kind: dynamic
  obstacles: 1
- file: gen164_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 1
- file: gen165_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen166_room_16_standing.yaml
  map: ../../maps/generated/room_16.yaml
  kind: standing
  obstacles: 2
- file: gen167_room_16_dynamic.yaml
  map: ../../maps/generated/room_16.yaml
  kind: dynamic
  obstacles: 3
- file: gen168_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen169_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen170_room_16_static.yaml
  map: ../../maps/generated/room_16.yaml
  kind: static
  obstacles: 0
- file: gen171_room_17_dynamic.yaml
  map: ../../maps/generated/room_17.yaml
  kind: dynamic
  obstacles: 2
- file: gen172_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 2
- file: gen173_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen174_room_17_standing.yaml
  map: ../../maps/generated/room_17.yaml
  kind: standing
  obstacles: 2
- file: gen175_room_17_dynamic.yaml
  map: ../../maps/generated/room_17.yaml
  kind: dynamic
  obstacles: 1
- file: gen176_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen177_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen178_room_17_static.yaml
  map: ../../maps/generated/room_17.yaml
  kind: static
  obstacles: 0
- file: gen179_room_17_dynamic.yaml
  map: ../../maps/generated/room_17.yaml
  kind: dynamic
  obstacles: 2
- file: gen180_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 3
- file: gen181_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen182_room_18_standing.yaml
  map: ../../maps/generated/room_18.yaml
  kind: standing
  obstacles: 3
- file: gen183_room_18_dynamic.yaml
  map: ../../maps/generated/room_18.yaml
  kind: dynamic
  obstacles: 1
- file: gen184_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen185_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 3
- file: gen186_room_18_static.yaml
  map: ../../maps/generated/room_18.yaml
  kind: static
  obstacles: 0
- file: gen187_room_18_dynamic.yaml
  map: ../../maps/generated/room_18.yaml
  kind: dynamic
  obstacles: 2
- file: gen188_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 3
- file: gen189_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen190_room_18_standing.yaml
  map: ../../maps/generated/room_18.yaml
  kind: standing
  obstacles: 1
- file: gen191_room_19_dynamic.yaml
  map: ../../maps/generated/room_19.yaml
  kind: dynamic
  obstacles: 1
- file: gen192_office_static.yaml
  map: ../../maps/office.yaml
  kind: static
  obstacles: 0
- file: gen193_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen194_room_19_static.yaml
  map: ../../maps/generated/room_19.yaml
  kind: static
  obstacles: 0
- file: gen195_room_19_dynamic.yaml
  map: ../../maps/generated/room_19.yaml
  kind: dynamic
  obstacles: 2
- file: gen196_office_standing.yaml
  map: ../../maps/office.yaml
  kind: standing
  obstacles: 1
- file: gen197_office_dynamic.yaml
  map: ../../maps/office.yaml
  kind: dynamic
  obstacles: 1
- file: gen198_room_19_standing.yaml
  map: ../../maps/generated/room_19.yaml
  kind: standing
  obstacles: 2
- file: gen199_room_19_dynamic.yaml
  map: ../../maps/generated/room_19.yaml
  kind: dynamic
  obstacles: 1
