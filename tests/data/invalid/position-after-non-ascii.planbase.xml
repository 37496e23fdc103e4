<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Columns count UTF-16 units, as QXmlStreamReader does">
  <plan name="Flügel ⚽ 𝄞"><description>é</description><variant><ballcarrier role="Ä" regions="1"/><free role="B"/></variant><step><actions><goalshot role="Ä"/></actions></step></plan>
</planbase>
<!-- expect: 3:100: plan 'Flügel ⚽ 𝄞', variant 1: free role 'B', which no ballcarrier or player condition of variant 1 binds -->
