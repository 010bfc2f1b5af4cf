<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>36</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9500000000000000e-01</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-01</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode></featureParams>
  <stageNum>13</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-9.696223736e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 4.984015599e-02</internalNodes>
          <leafValues>
            -5.422534943e-01 7.129629850e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 7.834117115e-02</internalNodes>
          <leafValues>
            -5.956799388e-01 4.239584208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -6.821597461e-03</internalNodes>
          <leafValues>
            -9.279041290e-01 2.242400795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -1.484586000e-01</internalNodes>
          <leafValues>
            6.897869110e-01 -3.088487089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -9.582430869e-02</internalNodes>
          <leafValues>
            9.139934778e-01 -2.714971006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 8.138371632e-03</internalNodes>
          <leafValues>
            3.078174889e-01 -8.340387344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -1.702565467e-03</internalNodes>
          <leafValues>
            -7.199168205e-01 3.388171494e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.300845504e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 7 -7.879669964e-02</internalNodes>
          <leafValues>
            7.267833352e-01 -4.295942783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.018121839e-01</internalNodes>
          <leafValues>
            5.249342918e-01 -5.052048564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 5.596069619e-03</internalNodes>
          <leafValues>
            2.226745337e-01 -9.131188989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 9.679637849e-03</internalNodes>
          <leafValues>
            2.579689324e-01 -7.612775564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -1.015910879e-02</internalNodes>
          <leafValues>
            -8.450687528e-01 1.592145413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 2.379573509e-02</internalNodes>
          <leafValues>
            1.415024251e-01 -8.751032352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 6.322782952e-03</internalNodes>
          <leafValues>
            1.776594669e-01 -7.184029818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -2.983630635e-03</internalNodes>
          <leafValues>
            3.100391328e-01 -4.666478634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -4.577340558e-03</internalNodes>
          <leafValues>
            -7.314989567e-01 1.608280689e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.205240965e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 16 5.279445648e-02</internalNodes>
          <leafValues>
            -5.026868582e-01 5.268816948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 1.630128827e-03</internalNodes>
          <leafValues>
            -7.228500843e-01 3.716606796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -5.068188906e-02</internalNodes>
          <leafValues>
            6.526735425e-01 -2.918309867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 1.912300587e-01</internalNodes>
          <leafValues>
            -2.246889621e-01 8.101492524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -2.748649567e-03</internalNodes>
          <leafValues>
            -7.519229054e-01 2.717618346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -6.628240645e-02</internalNodes>
          <leafValues>
            5.847820640e-01 -2.800105214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 1.297976938e-03</internalNodes>
          <leafValues>
            1.862633824e-01 -8.314437866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.835161587e-03</internalNodes>
          <leafValues>
            3.529174030e-01 -4.515272379e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.303993464e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 -2.044596672e-01</internalNodes>
          <leafValues>
            7.004754543e-01 -3.228634000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 7.801881060e-03</internalNodes>
          <leafValues>
            2.136111856e-01 -9.109572172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -1.152307354e-02</internalNodes>
          <leafValues>
            2.832977772e-01 -5.173045993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -2.438092371e-03</internalNodes>
          <leafValues>
            -8.387040496e-01 1.645214707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 2.295491286e-03</internalNodes>
          <leafValues>
            1.608391106e-01 -7.621688843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 2.063429728e-02</internalNodes>
          <leafValues>
            -2.572413981e-01 5.594270825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 5.914979149e-03</internalNodes>
          <leafValues>
            -4.296477735e-01 3.999362588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -1.607142389e-01</internalNodes>
          <leafValues>
            -8.514227271e-01 1.441889703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 1.120604109e-02</internalNodes>
          <leafValues>
            -2.251260579e-01 6.751590371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -4.949974827e-03</internalNodes>
          <leafValues>
            5.827047229e-01 -2.349709868e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.210237741e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 34 -3.918974660e-03</internalNodes>
          <leafValues>
            5.270192027e-01 -3.979815841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -1.797433197e-02</internalNodes>
          <leafValues>
            3.318575025e-01 -4.178998172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 9.752564132e-03</internalNodes>
          <leafValues>
            1.611012369e-01 -7.546105385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -8.415808901e-03</internalNodes>
          <leafValues>
            -8.121017814e-01 1.674087644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 4.566574935e-04</internalNodes>
          <leafValues>
            1.965801567e-01 -7.133004665e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 3.333753906e-03</internalNodes>
          <leafValues>
            -2.580846548e-01 5.389035940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -2.378029458e-04</internalNodes>
          <leafValues>
            -5.340093374e-01 2.397894561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 8.755894378e-03</internalNodes>
          <leafValues>
            -2.286570221e-01 6.139200330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 1.170213241e-02</internalNodes>
          <leafValues>
            -5.514174104e-01 2.961060107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -3.380293958e-03</internalNodes>
          <leafValues>
            3.914958835e-01 -3.039430976e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 1.137696058e-01</internalNodes>
          <leafValues>
            -1.919658482e-01 7.256127000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 5.290240794e-02</internalNodes>
          <leafValues>
            -3.604981303e-01 3.863684833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 2.898634411e-03</internalNodes>
          <leafValues>
            1.444922388e-01 -7.255023122e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-9.259356856e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 -2.682561874e-01</internalNodes>
          <leafValues>
            7.191129923e-01 -2.230592817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -6.132348441e-03</internalNodes>
          <leafValues>
            -7.935104966e-01 1.788716018e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.960242866e-03</internalNodes>
          <leafValues>
            5.636000633e-01 -2.428990901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -4.355520755e-02</internalNodes>
          <leafValues>
            2.667810321e-01 -4.953299761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 1.056198776e-02</internalNodes>
          <leafValues>
            1.551084965e-01 -8.417720795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.159181967e-01</internalNodes>
          <leafValues>
            6.520497799e-01 -1.876399964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 2.409829292e-03</internalNodes>
          <leafValues>
            -4.645026624e-01 2.907081544e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 6.962361280e-03</internalNodes>
          <leafValues>
            1.507719308e-01 -8.227908611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 3.053143993e-02</internalNodes>
          <leafValues>
            -2.088134289e-01 6.725905538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 3.578290343e-02</internalNodes>
          <leafValues>
            -1.598180532e-01 6.493102312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -5.814980832e-04</internalNodes>
          <leafValues>
            -5.786876678e-01 1.848065406e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.236753702e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 56 1.212471351e-02</internalNodes>
          <leafValues>
            -4.038076103e-01 4.021956027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 2.635273850e-04</internalNodes>
          <leafValues>
            2.251014560e-01 -6.532807350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -3.409282072e-04</internalNodes>
          <leafValues>
            -5.772304535e-01 2.236192971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 4.846679047e-03</internalNodes>
          <leafValues>
            1.330405027e-01 -8.705173135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 3.043676727e-03</internalNodes>
          <leafValues>
            -3.208745718e-01 4.281558096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 5.572802573e-02</internalNodes>
          <leafValues>
            -2.745498419e-01 4.474582672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -2.430262975e-03</internalNodes>
          <leafValues>
            -6.045312881e-01 1.772272140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -8.385343477e-03</internalNodes>
          <leafValues>
            -8.331258893e-01 1.265095025e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 9.041903540e-03</internalNodes>
          <leafValues>
            -3.578013778e-01 3.281464279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -1.907282136e-02</internalNodes>
          <leafValues>
            5.580128431e-01 -2.138136327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 4.189270083e-03</internalNodes>
          <leafValues>
            -1.830988377e-01 5.688686967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 2.940953709e-03</internalNodes>
          <leafValues>
            -2.119317353e-01 5.389562845e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.184424758e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 68 9.543789551e-03</internalNodes>
          <leafValues>
            -4.977462888e-01 3.158970177e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.727115829e-03</internalNodes>
          <leafValues>
            -2.440818995e-01 4.694664776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 2.105484009e-01</internalNodes>
          <leafValues>
            -1.668794155e-01 6.903914213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 5.120691285e-02</internalNodes>
          <leafValues>
            -2.481298298e-01 4.492665529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 2.760559134e-02</internalNodes>
          <leafValues>
            -2.227152735e-01 4.742415249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 8.514050394e-03</internalNodes>
          <leafValues>
            -2.202083170e-01 4.713301063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -6.476094946e-03</internalNodes>
          <leafValues>
            4.919236302e-01 -2.399660796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -4.416717216e-02</internalNodes>
          <leafValues>
            4.950171709e-01 -2.304135412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -1.676437855e-01</internalNodes>
          <leafValues>
            7.099795341e-01 -1.727276891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -6.634633057e-03</internalNodes>
          <leafValues>
            6.263672113e-01 -1.438039094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -2.008768963e-03</internalNodes>
          <leafValues>
            -7.740988135e-01 1.882005036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 6.895572878e-03</internalNodes>
          <leafValues>
            -4.931529164e-01 1.960794628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 5.121037830e-03</internalNodes>
          <leafValues>
            1.583852172e-01 -7.137099504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 5.262423307e-03</internalNodes>
          <leafValues>
            -2.073304355e-01 5.652203560e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.151887894e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 81 1.313493773e-02</internalNodes>
          <leafValues>
            -4.367396533e-01 3.047538102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -2.063859429e-04</internalNodes>
          <leafValues>
            -7.157086730e-01 1.995501816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 1.446338865e-04</internalNodes>
          <leafValues>
            1.888721883e-01 -5.182716846e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -2.846692502e-01</internalNodes>
          <leafValues>
            -8.138560653e-01 1.120936424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 6.838927977e-03</internalNodes>
          <leafValues>
            -3.205360770e-01 3.698356450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -2.030335180e-02</internalNodes>
          <leafValues>
            3.114841580e-01 -3.403894007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 1.616715826e-02</internalNodes>
          <leafValues>
            1.040046811e-01 -8.826869130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.364704454e-03</internalNodes>
          <leafValues>
            -2.276486009e-01 4.385544658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -6.308238488e-03</internalNodes>
          <leafValues>
            5.560216904e-01 -1.497442722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 2.971332520e-03</internalNodes>
          <leafValues>
            -1.362612545e-01 6.942306757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -2.393678064e-03</internalNodes>
          <leafValues>
            3.595784307e-01 -3.162966371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -3.935649293e-04</internalNodes>
          <leafValues>
            -5.595210195e-01 1.683968753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 4.102637176e-04</internalNodes>
          <leafValues>
            1.512737125e-01 -5.871798992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 2.606461570e-02</internalNodes>
          <leafValues>
            8.788070828e-02 -7.630660534e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.082499981e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 94 4.963285476e-02</internalNodes>
          <leafValues>
            -4.454600811e-01 3.098770678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -7.926136255e-03</internalNodes>
          <leafValues>
            -7.217903137e-01 1.523763984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.814332046e-02</internalNodes>
          <leafValues>
            5.002844930e-01 -1.897494197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -1.660109614e-03</internalNodes>
          <leafValues>
            2.568963170e-01 -3.713738620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 6.333748344e-03</internalNodes>
          <leafValues>
            1.064437255e-01 -8.055524826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -3.031919152e-02</internalNodes>
          <leafValues>
            6.498438120e-01 -1.534589380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -2.288760804e-02</internalNodes>
          <leafValues>
            -7.193393111e-01 1.364384443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 1.672525331e-02</internalNodes>
          <leafValues>
            -1.957258284e-01 4.950698614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -9.823767468e-03</internalNodes>
          <leafValues>
            3.287745416e-01 -3.015864491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 5.786329973e-03</internalNodes>
          <leafValues>
            -2.898249030e-01 3.235187232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.314594876e-03</internalNodes>
          <leafValues>
            -6.679702997e-01 1.263974607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -6.051230431e-01</internalNodes>
          <leafValues>
            -8.754521608e-01 9.610775113e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 1.325912774e-03</internalNodes>
          <leafValues>
            1.036493704e-01 -6.996533275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -1.453025034e-03</internalNodes>
          <leafValues>
            -7.748946548e-01 6.293308735e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 3.808014793e-03</internalNodes>
          <leafValues>
            -1.773888320e-01 4.043482244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 8.345683105e-03</internalNodes>
          <leafValues>
            1.010461599e-01 -6.770089269e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-8.054293394e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 110 1.817478798e-03</internalNodes>
          <leafValues>
            -2.361111045e-01 6.042267084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 8.210904896e-03</internalNodes>
          <leafValues>
            2.060932815e-01 -7.095506787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 1.497223228e-02</internalNodes>
          <leafValues>
            -2.677842379e-01 3.809519112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 5.341997836e-03</internalNodes>
          <leafValues>
            -1.890749782e-01 6.726365089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 1.567936706e-04</internalNodes>
          <leafValues>
            1.777843088e-01 -6.123285294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 1.182460692e-03</internalNodes>
          <leafValues>
            -4.214275777e-01 2.627278864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -5.534232594e-03</internalNodes>
          <leafValues>
            -7.863724828e-01 1.330449581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 8.363140747e-03</internalNodes>
          <leafValues>
            9.614662826e-02 -7.820901275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -7.379567251e-03</internalNodes>
          <leafValues>
            4.073991776e-01 -2.248541266e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -4.529783130e-02</internalNodes>
          <leafValues>
            3.832611144e-01 -3.011042178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 7.615489513e-02</internalNodes>
          <leafValues>
            -2.222239375e-01 4.816652834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.973603666e-01</internalNodes>
          <leafValues>
            -7.747270465e-01 1.626633704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -1.502826810e-02</internalNodes>
          <leafValues>
            1.488066465e-01 -5.585404634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 3.166105598e-02</internalNodes>
          <leafValues>
            -1.491677463e-01 7.254520059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -9.643509984e-04</internalNodes>
          <leafValues>
            4.165245295e-01 -2.344051898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -4.310552962e-03</internalNodes>
          <leafValues>
            -7.913096547e-01 1.009496525e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-3.779137135e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 30 4.325008951e-03</internalNodes>
          <leafValues>
            1.629502624e-01 7.745726705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 6.531245075e-03</internalNodes>
          <leafValues>
            3.288645148e-01 -4.660875499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -5.053785443e-02</internalNodes>
          <leafValues>
            6.226890087e-01 -1.583630294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 1.183274575e-02</internalNodes>
          <leafValues>
            -2.112178355e-01 4.536159635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -2.479961258e-04</internalNodes>
          <leafValues>
            -5.036527514e-01 1.848492473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -1.221727207e-02</internalNodes>
          <leafValues>
            2.358503044e-01 -3.760420680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -4.924088717e-03</internalNodes>
          <leafValues>
            3.265317976e-01 -2.797403038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 7.843589783e-02</internalNodes>
          <leafValues>
            -2.550712824e-01 3.547355831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 1.170002483e-02</internalNodes>
          <leafValues>
            -1.697271615e-01 6.007885933e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -4.324038513e-03</internalNodes>
          <leafValues>
            2.963687479e-01 -3.350090384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -5.190864671e-03</internalNodes>
          <leafValues>
            -6.409681439e-01 1.731823683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -9.252567776e-03</internalNodes>
          <leafValues>
            -8.090369105e-01 6.220347434e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 2.540583373e-04</internalNodes>
          <leafValues>
            1.288537681e-01 -5.079544783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 1.582139730e-02</internalNodes>
          <leafValues>
            7.684589922e-02 -9.648277164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -1.278092265e-01</internalNodes>
          <leafValues>
            -7.544923425e-01 7.954204082e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -8.031846955e-04</internalNodes>
          <leafValues>
            -5.283482671e-01 1.279516816e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-2.682682276e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 27 2.864329610e-03</internalNodes>
          <leafValues>
            8.324125409e-01 -5.833333135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1.988348551e-03</internalNodes>
          <leafValues>
            -2.511650920e-01 5.800282359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 1.315056998e-02</internalNodes>
          <leafValues>
            -1.536450982e-01 6.179717779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 2.804636955e-03</internalNodes>
          <leafValues>
            -2.045798600e-01 5.087961555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -2.686791122e-03</internalNodes>
          <leafValues>
            5.566862226e-01 -2.182297856e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -2.409064211e-03</internalNodes>
          <leafValues>
            4.338171184e-01 -2.319875360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -6.204479141e-04</internalNodes>
          <leafValues>
            4.034371376e-01 -3.108046353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -2.242164453e-03</internalNodes>
          <leafValues>
            -8.952791691e-01 1.425404400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -3.509113099e-03</internalNodes>
          <leafValues>
            -7.553249002e-01 1.198016554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -3.199859289e-03</internalNodes>
          <leafValues>
            4.930983484e-01 -2.497452796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -1.252570655e-02</internalNodes>
          <leafValues>
            5.323461294e-01 -2.086206377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -2.247743541e-04</internalNodes>
          <leafValues>
            -6.082460880e-01 1.718087494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 1.726036076e-03</internalNodes>
          <leafValues>
            -2.221449912e-01 4.927944541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -6.331611658e-04</internalNodes>
          <leafValues>
            4.140161574e-01 -2.555255592e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          9 3 12 9 -1.0</_>
        <_>
          13 3 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 18 14 -1.0</_>
        <_>
          27 1 9 14 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 15 4 -1.0</_>
        <_>
          9 6 15 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 15 -1.0</_>
        <_>
          5 1 5 15 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 12 6 -1.0</_>
        <_>
          20 4 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 24 4 -1.0</_>
        <_>
          4 9 24 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 18 2 -1.0</_>
        <_>
          12 9 18 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 15 5 -1.0</_>
        <_>
          19 5 5 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 16 -1.0</_>
        <_>
          6 0 6 16 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 21 4 -1.0</_>
        <_>
          10 9 21 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 30 2 -1.0</_>
        <_>
          16 6 10 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 5 12 6 -1.0</_>
        <_>
          22 8 12 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 22 2 -1.0</_>
        <_>
          19 8 11 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 5 9 6 -1.0</_>
        <_>
          22 8 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 18 1 -1.0</_>
        <_>
          7 2 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 13 9 -1.0</_>
        <_>
          14 7 13 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 12 10 -1.0</_>
        <_>
          14 2 4 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 20 2 -1.0</_>
        <_>
          26 7 10 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 13 -1.0</_>
        <_>
          3 0 3 13 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 3 15 10 -1.0</_>
        <_>
          25 3 5 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 27 2 -1.0</_>
        <_>
          4 8 27 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 34 4 -1.0</_>
        <_>
          1 2 34 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 9 2 -1.0</_>
        <_>
          14 8 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 6 2 -1.0</_>
        <_>
          7 1 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 15 11 -1.0</_>
        <_>
          19 2 5 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 20 1 -1.0</_>
        <_>
          19 7 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 18 4 -1.0</_>
        <_>
          7 12 6 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 18 2 -1.0</_>
        <_>
          12 8 18 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 21 2 -1.0</_>
        <_>
          12 8 21 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 31 2 -1.0</_>
        <_>
          2 15 31 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 12 1 -1.0</_>
        <_>
          13 7 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 24 12 -1.0</_>
        <_>
          21 1 12 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 6 8 -1.0</_>
        <_>
          19 4 2 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 3 13 -1.0</_>
        <_>
          20 2 1 13 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 9 6 2 -1.0</_>
        <_>
          21 9 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 15 4 -1.0</_>
        <_>
          7 1 5 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 24 1 -1.0</_>
        <_>
          17 8 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 4 10 6 -1.0</_>
        <_>
          20 7 10 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 5 1 6 -1.0</_>
        <_>
          27 8 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 7 -1.0</_>
        <_>
          8 3 1 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 6 13 -1.0</_>
        <_>
          21 2 2 13 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 18 3 -1.0</_>
        <_>
          26 10 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 0 6 8 -1.0</_>
        <_>
          28 0 3 4 2.0</_>
        <_>
          31 4 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 28 4 -1.0</_>
        <_>
          1 14 28 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 12 15 -1.0</_>
        <_>
          14 1 4 15 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 26 2 -1.0</_>
        <_>
          1 8 26 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 16 6 -1.0</_>
        <_>
          12 8 16 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 0 3 3 -1.0</_>
        <_>
          26 1 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 18 8 -1.0</_>
        <_>
          7 7 6 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 24 1 -1.0</_>
        <_>
          19 7 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 30 4 -1.0</_>
        <_>
          2 2 30 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 6 10 1 -1.0</_>
        <_>
          25 6 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 14 4 -1.0</_>
        <_>
          16 8 14 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 9 12 -1.0</_>
        <_>
          19 0 3 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 9 9 -1.0</_>
        <_>
          22 4 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 4 2 6 -1.0</_>
        <_>
          27 7 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 12 2 -1.0</_>
        <_>
          12 6 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 5 1 4 -1.0</_>
        <_>
          28 7 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 2 4 -1.0</_>
        <_>
          16 6 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 27 1 -1.0</_>
        <_>
          18 7 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 10 6 6 -1.0</_>
        <_>
          27 10 3 3 2.0</_>
        <_>
          30 13 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 27 4 -1.0</_>
        <_>
          3 14 27 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 20 2 -1.0</_>
        <_>
          7 9 20 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 29 6 -1.0</_>
        <_>
          3 7 29 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 8 2 -1.0</_>
        <_>
          24 8 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 6 11 -1.0</_>
        <_>
          3 3 2 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 3 11 -1.0</_>
        <_>
          4 1 1 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 3 7 -1.0</_>
        <_>
          9 3 1 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 12 2 -1.0</_>
        <_>
          13 8 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 14 3 2 -1.0</_>
        <_>
          26 15 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 0 8 13 -1.0</_>
        <_>
          32 0 4 13 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 9 11 -1.0</_>
        <_>
          17 1 3 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 9 4 -1.0</_>
        <_>
          10 6 3 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 4 9 -1.0</_>
        <_>
          9 3 2 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 12 -1.0</_>
        <_>
          3 1 3 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 12 8 -1.0</_>
        <_>
          18 3 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 6 4 -1.0</_>
        <_>
          23 5 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 16 2 -1.0</_>
        <_>
          7 7 8 1 2.0</_>
        <_>
          15 8 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 16 1 -1.0</_>
        <_>
          26 8 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 22 4 -1.0</_>
        <_>
          5 6 11 2 2.0</_>
        <_>
          16 8 11 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 3 11 -1.0</_>
        <_>
          10 2 1 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 9 16 -1.0</_>
        <_>
          12 0 3 16 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 2 2 -1.0</_>
        <_>
          15 6 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 26 16 -1.0</_>
        <_>
          17 0 13 16 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 12 1 -1.0</_>
        <_>
          15 6 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 13 6 -1.0</_>
        <_>
          7 2 13 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 18 6 -1.0</_>
        <_>
          17 4 9 3 2.0</_>
        <_>
          26 7 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 1 -1.0</_>
        <_>
          9 6 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 2 12 -1.0</_>
        <_>
          9 2 1 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 10 2 -1.0</_>
        <_>
          18 7 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 6 2 -1.0</_>
        <_>
          20 4 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 9 3 2 -1.0</_>
        <_>
          26 10 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 8 2 4 -1.0</_>
        <_>
          28 10 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 30 12 -1.0</_>
        <_>
          16 2 10 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 12 11 -1.0</_>
        <_>
          13 0 4 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 30 4 -1.0</_>
        <_>
          3 6 15 2 2.0</_>
        <_>
          18 8 15 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 2 6 11 -1.0</_>
        <_>
          31 2 2 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 4 -1.0</_>
        <_>
          7 12 2 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 22 1 -1.0</_>
        <_>
          19 8 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 2 6 9 -1.0</_>
        <_>
          33 2 3 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 26 2 -1.0</_>
        <_>
          23 7 13 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 9 7 -1.0</_>
        <_>
          18 3 3 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 24 2 -1.0</_>
        <_>
          5 1 24 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 10 6 4 -1.0</_>
        <_>
          23 10 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 11 2 -1.0</_>
        <_>
          7 8 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 33 15 -1.0</_>
        <_>
          14 0 11 15 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 12 2 -1.0</_>
        <_>
          11 8 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 8 2 -1.0</_>
        <_>
          12 8 4 1 2.0</_>
        <_>
          16 9 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 11 -1.0</_>
        <_>
          8 3 1 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 3 -1.0</_>
        <_>
          7 0 6 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 8 1 -1.0</_>
        <_>
          25 9 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 24 1 -1.0</_>
        <_>
          19 6 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 9 10 -1.0</_>
        <_>
          11 2 3 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 10 5 -1.0</_>
        <_>
          17 5 5 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 2 2 -1.0</_>
        <_>
          15 8 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 9 1 -1.0</_>
        <_>
          15 8 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 4 5 6 -1.0</_>
        <_>
          23 7 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 9 -1.0</_>
        <_>
          2 2 2 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 15 -1.0</_>
        <_>
          5 0 3 15 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 15 4 -1.0</_>
        <_>
          14 6 5 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 22 16 -1.0</_>
        <_>
          19 0 11 16 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 30 7 -1.0</_>
        <_>
          16 0 10 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 3 3 -1.0</_>
        <_>
          21 5 1 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 6 4 -1.0</_>
        <_>
          3 7 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 24 1 -1.0</_>
        <_>
          20 6 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 2 8 11 -1.0</_>
        <_>
          32 2 4 11 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 20 2 -1.0</_>
        <_>
          0 15 20 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 3 2 -1.0</_>
        <_>
          13 9 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 8 12 -1.0</_>
        <_>
          7 4 4 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 5 9 2 -1.0</_>
        <_>
          29 5 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 16 7 -1.0</_>
        <_>
          25 5 8 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 18 3 -1.0</_>
        <_>
          17 8 6 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 8 6 8 -1.0</_>
        <_>
          21 8 3 4 2.0</_>
        <_>
          24 12 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 22 4 -1.0</_>
        <_>
          3 4 11 2 2.0</_>
        <_>
          14 6 11 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 30 4 -1.0</_>
        <_>
          2 7 15 2 2.0</_>
        <_>
          17 9 15 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 24 1 -1.0</_>
        <_>
          18 7 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 22 6 -1.0</_>
        <_>
          13 1 11 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 5 3 6 -1.0</_>
        <_>
          26 8 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 9 7 -1.0</_>
        <_>
          13 9 3 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 6 14 -1.0</_>
        <_>
          10 2 2 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 4 4 -1.0</_>
        <_>
          22 0 2 2 2.0</_>
        <_>
          24 2 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 6 3 -1.0</_>
        <_>
          19 9 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 4 1 -1.0</_>
        <_>
          9 6 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 8 2 -1.0</_>
        <_>
          13 8 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 22 1 -1.0</_>
        <_>
          25 8 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 13 9 3 -1.0</_>
        <_>
          23 14 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 7 6 -1.0</_>
        <_>
          2 2 7 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 3 2 -1.0</_>
        <_>
          14 6 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 3 6 -1.0</_>
        <_>
          9 5 1 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 2 3 -1.0</_>
        <_>
          8 9 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
